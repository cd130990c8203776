#ifndef granular_dem_contact_model_h
#define granular_dem_contact_model_h

/**
 * @file
 * One contact law assembled from its four sub-models. The law itself is one
 * template (src/dem/contact_law.h): compute() runs it through the abstract
 * sub-models, the pair and wall loops through the concrete ones.
 */

#include <granular/dem/contact_submodels.h>

#include <memory>
#include <string>

namespace granular::dem
{
  struct ContactForce
  {
    Vector3 force = Vector3::Zero(); ///< [N] on particle i (the partner gets -force)
    double  normal_force = 0.0;      ///< [N] signed normal part (elastic + damping)
  };

  struct ContactModelKeywords
  {
    std::string normal     = "hertz/material";
    std::string damping    = "hertz/liggghts";
    std::string tangential = "mindlin";
    std::string friction   = "coulomb";
  };

  class ContactModel
  {
  public:
    explicit ContactModel(const ContactModelKeywords &keywords = {});

    /**
     * Force on i for one time step dt [s]. `history` is the tangential spring
     * displacement ξ [m] of this contact, updated in place (projected onto
     * the current tangent plane, incremented by v_t dt, rescaled at the
     * Coulomb limit so that |F_t| = μ|F_n| exactly while sliding).
     */
    ContactForce compute(const ContactGeometry &g, const PairCoefficients &c,
                         Vector3 &history, double dt) const;

    /// Normal spring energy [J] at this geometry (on demand: not needed per step).
    double elastic_energy(const ContactGeometry &g, const PairCoefficients &c) const
    {
      return normal_model->energy(g, c);
    }

    /// Fills the prefactors of c; call once per pair of species.
    void prepare(PairCoefficients &c) const;

    const NormalModel     &normal() const { return *normal_model; }
    const DampingModel    &damping() const { return *damping_model; }
    const TangentialModel &tangential() const { return *tangential_model; }
    const FrictionModel   &friction() const { return *friction_model; }
    const ContactModelKeywords &keywords() const { return names; }

  private:
    ContactModelKeywords             names;
    std::shared_ptr<NormalModel>     normal_model;
    std::shared_ptr<DampingModel>    damping_model;
    std::shared_ptr<TangentialModel> tangential_model;
    std::shared_ptr<FrictionModel>   friction_model;
  };
} // namespace granular::dem

#endif
