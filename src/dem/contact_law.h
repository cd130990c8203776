#ifndef granular_dem_contact_law_h
#define granular_dem_contact_law_h

// Private to src/dem: the contact law as one template over its four parts
// (normal, damping, tangential, friction). ContactModel::compute() runs it
// on the abstract sub-model classes (virtual calls); the force loop runs it
// on the concrete, final classes that with_contact_law() finds, so that the
// compiler inlines the whole law into the loop. Same arithmetic either way.

#include <granular/dem/contact_model.h>

#include "contact_submodels_impl.h"

#include <cmath>
#include <utility>

namespace granular::dem
{
  template <class Normal, class Damping, class Tangential, class Friction>
  struct ContactLaw
  {
    const Normal     &normal;
    const Damping    &damping;
    const Tangential &tangential;
    const Friction   &friction;

    /// See ContactModel::compute(). The same arithmetic as lane().
    ContactForce compute(const ContactGeometry &g, const PairCoefficients &c, Vector3 &history,
                         double dt) const
    {
      ContactForce out;
      double       f[3];
      out.normal_force = lane(g, g.normal.data(), g.v_rel.data(), history.data(), f, c, dt);
      out.force        = Vector3(f[0], f[1], f[2]);
      return out;
    }

    /**
     * The law on plain numbers: unit normal n (from j to i), relative
     * velocity v of the contact points, tangential spring h (updated), force
     * f on i; returns the normal force. g supplies δ, R*, m*. No branch, only
     * selects, so that a loop over a batch of contacts vectorises
     * (system_forces.cc); each select keeps the value the branch of the plain
     * law would give, bit for bit.
     */
    double lane(const ContactGeometry &g, const double *n, const double *v, double *h, double *f,
                const PairCoefficients &c, double dt) const
    {
      const double v_n = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
      const NormalResponse elastic = normal.response(g, c);
      // No clamp of attractive damping force at the end of the contact: the
      // restitution mappings (Eq. 2.4, LIGGGHTS) assume the unclamped law.
      const double normal_force =
        elastic.force - damping.coefficient(g, c, elastic.stiffness) * v_n;
      #pragma GCC unroll 3
      for (int k = 0; k < 3; ++k)
        f[k] = normal_force * n[k];
      if (!tangential.active())
        return normal_force;

      double v_t[3];
      #pragma GCC unroll 3
      for (int k = 0; k < 3; ++k)
        v_t[k] = v[k] - v_n * n[k];
      // The contact plane turns with the pair: project the stored spring onto
      // the current plane and keep its length (LAMMPS' history rotation).
      const double old_length = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
      const double h_n        = h[0] * n[0] + h[1] * n[1] + h[2] * n[2];
      #pragma GCC unroll 3
      for (int k = 0; k < 3; ++k)
        h[k] -= h_n * n[k];
      const double new_length = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
      const double turn       = new_length > 0.0 ? old_length / new_length : 1.0;
      #pragma GCC unroll 3
      for (int k = 0; k < 3; ++k)
        h[k] = h[k] * turn + v_t[k] * dt;

      const double k_t = tangential.stiffness(g, c);
      const double c_t = tangential.damping(g, c, k_t);
      double       f_t[3];
      #pragma GCC unroll 3
      for (int k = 0; k < 3; ++k)
        f_t[k] = -k_t * h[k] - c_t * v_t[k];

      // Sliding: cap at the Coulomb limit and shorten the spring so that it
      // carries exactly that force (history rescaling, Eq. 2.14). While
      // sliding |f_t| > f_max >= 0, so the quotient is finite.
      const double f_max   = friction.limit(std::abs(normal_force), c);
      const double f_mag   = std::sqrt(f_t[0] * f_t[0] + f_t[1] * f_t[1] + f_t[2] * f_t[2]);
      const bool   sliding = f_mag > f_max;
      const double cap     = sliding ? f_max / f_mag : 1.0;
      const bool   shorten = sliding & (k_t > 0.0);
      #pragma GCC unroll 3
      for (int k = 0; k < 3; ++k)
        {
          f_t[k] *= cap;
          h[k] = shorten ? -(f_t[k] + c_t * v_t[k]) / k_t : h[k];
          f[k] += f_t[k];
        }
      return normal_force;
    }
  };

  namespace contact_law_detail
  {
    /// Calls next(concrete) with the first of Types that `model` is; false if none.
    template <class... Types, class Base, class Next>
    bool as_one_of(const Base &model, Next &&next)
    {
      return ((dynamic_cast<const Types *>(&model) != nullptr &&
               (next(static_cast<const Types &>(model)), true)) ||
              ...);
    }

    template <class... Types, class Base>
    bool is_one_of(const Base &model)
    {
      return ((dynamic_cast<const Types *>(&model) != nullptr) || ...);
    }

    template <class T>
    using plain = std::decay_t<T>;
  } // namespace contact_law_detail

  /**
   * Calls f(law) with a ContactLaw over the concrete sub-model classes of
   * `model` (one instantiation of f per combination of the built-in models),
   * or over the abstract classes if some part is a model not listed here.
   */
  template <class F>
  void with_contact_law(const ContactModel &model, F &&f)
  {
    using namespace contact_law_detail;
    const bool known = is_one_of<HertzNormalOf<true>, HertzNormalOf<false>, HookeNormal>(model.normal()) &&
                       is_one_of<RestitutionDamping, NoDamping, LinearDamping>(model.damping()) &&
                       is_one_of<MindlinTangential, NoTangential, LinearTangential>(model.tangential()) &&
                       is_one_of<CoulombFriction>(model.friction());
    if (!known)
      {
        f(ContactLaw<NormalModel, DampingModel, TangentialModel, FrictionModel>{
          model.normal(), model.damping(), model.tangential(), model.friction()});
        return;
      }
    as_one_of<HertzNormalOf<true>, HertzNormalOf<false>, HookeNormal>(model.normal(), [&](const auto &n) {
      as_one_of<RestitutionDamping, NoDamping, LinearDamping>(model.damping(), [&](const auto &d) {
        as_one_of<MindlinTangential, NoTangential, LinearTangential>(model.tangential(), [&](const auto &t) {
          as_one_of<CoulombFriction>(model.friction(), [&](const auto &fr) {
            f(ContactLaw<plain<decltype(n)>, plain<decltype(d)>, plain<decltype(t)>,
                         plain<decltype(fr)>>{n, d, t, fr});
          });
        });
      });
    });
  }
} // namespace granular::dem

#endif
