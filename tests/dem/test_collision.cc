// Head-on two-particle collisions against the analytic restitution and
// contact times of thesis ch. 2 (Eq. 2.3–2.9) and Hertz theory.
#include "collision_probe.h"
#include "dem_test_setup.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::dem;
using namespace granular::dem::testing;

namespace
{
  using CollisionResult = CollisionMeasurement;

  /// Two equal spheres (d = 5 mm, ρ = 2500) approach at relative speed v.
  /// The contact time is measured between the interpolated zero crossings of δ.
  CollisionResult collide(const ContactModelKeywords &model, Material mat, double k_n, double v,
                          double fraction)
  {
    const double r = 2.5e-3;
    SpringCoefficients springs;
    springs.k_n = k_n;
    DemSystem sys(open_box(0.1), {mat}, springs, model, quiet_settings(fraction));
    sys.add_particle(0, r, Vector3(-r - 1e-5, 0, 0), Vector3(0.5 * v, 0, 0));
    sys.add_particle(0, r, Vector3(r + 1e-5, 0, 0), Vector3(-0.5 * v, 0, 0));
    return measure_collision(sys, Vector3::UnitX(), v);
  }
} // namespace

TEST_CASE("LSD restitution and contact time equal Eq. 2.4 and pi/sqrt(w0^2 - g^2)", "[dem][collision]")
{
  for (const double e : {0.06, 0.3, 0.88, 0.98})
    {
      Material mat;
      mat.restitution = e;
      const double k_n = 1e5;
      // 400 steps per contact: velocity Verlet evaluates the dashpot with the
      // half-step velocity (as LIGGGHTS does), a first-order error in e:
      // measured |Δe| <= 8.6e-4 here, 2.3e-3 at 200 steps per contact (e = 0.3);
      // the phase of first touch within a step adds a non-monotone part.
      const CollisionResult res = collide(lsd(), mat, k_n, 1.0, 0.0025);
      const double m_eff  = 0.5 * 2500 * 4.0 / 3.0 * M_PI * std::pow(2.5e-3, 3);
      const double omega0 = std::sqrt(k_n / m_eff);
      const double gamma  = -restitution_beta(e) * omega0; // Eq. 2.4
      const double t_c    = M_PI / std::sqrt(omega0 * omega0 - gamma * gamma);
      INFO("e = " << e << ": measured " << res.restitution << ", t_c " << res.contact_time
                  << " vs " << t_c);
      CHECK(res.restitution == Approx(e).margin(2e-3));
      // Crossings are interpolated linearly: error ~ dt² δ''/δ' ≪ dt; allow 1%.
      CHECK(res.contact_time == Approx(t_c).epsilon(1e-2));
    }
}

TEST_CASE("Hertz restitution equals the set e (LIGGGHTS damping)", "[dem][collision]")
{
  for (const double e : {0.06, 0.3, 0.88, 0.98})
    for (const double v : {0.1, 1.0})
      {
        Material mat;
        mat.restitution = e;
        const CollisionResult res = collide(hertz(), mat, 0, v, 0.0025);
        INFO("e = " << e << ", v = " << v << ": measured " << res.restitution);
        // Same half-step dashpot error as for LSD; e of this law is speed independent.
        CHECK(res.restitution == Approx(e).margin(2e-3));
      }
}

TEST_CASE("Elastic Hertz contact time is 2.87 (m*^2/(R* E*^2 v))^(1/5)", "[dem][collision]")
{
  Material mat;
  mat.restitution = 1.0;
  for (const double v : {0.05, 0.5, 5.0})
    {
      const CollisionResult res =
        collide({"hertz/material", "none", "none", "coulomb"}, mat, 0, v, 0.005);
      const double m_eff = 0.5 * 2500 * 4.0 / 3.0 * M_PI * std::pow(2.5e-3, 3);
      const double r_eff = 1.25e-3;
      const double y_eff = 1.0 / (2 * (1 - 0.09) / mat.youngs_modulus);
      const double t_c = 2.87 * std::pow(m_eff * m_eff / (r_eff * y_eff * y_eff * v), 0.2);
      INFO("v = " << v << ": measured " << res.contact_time << " s vs " << t_c << " s");
      // 2.87 is the rounded 2.8683 (0.06 %); 200 steps per contact.
      CHECK(res.contact_time == Approx(t_c).epsilon(2e-3));
      CHECK(res.restitution == Approx(1.0).margin(1e-6));
    }
}

TEST_CASE("LIGGGHTS Hertz damping reproduces params.txt and the exact restitution map", "[dem][collision]")
{
  // params.txt: c = -2 sqrt(5/6) β sqrt(2) = 0.104976 for e = 0.88 (γ_n = c sqrt(Y* a m*)).
  PairCoefficients c = mix(Material{}, Material{}, SpringCoefficients{});
  ContactModel     model({"hertz/material", "hertz/liggghts", "mindlin", "coulomb"});
  model.prepare(c);
  CHECK(c.youngs_eff == Approx(2.747253e7).epsilon(1e-6));
  CHECK(c.shear_eff == Approx(5.656109e6).epsilon(1e-6));
  CHECK(c.damping_prefactor * std::sqrt(2.0) == Approx(0.104976).epsilon(1e-5));
  // The closed form equals the prefactor found by integrating the
  // dimensionless Hertz collision and bisecting on e (error ~1e-7 in e).
  for (const double e : {0.06, 0.3, 0.88, 0.98})
    {
      PairCoefficients ce = c;
      ce.restitution      = e;
      model.prepare(ce);
      CHECK(ce.damping_prefactor == Approx(hertz_damping_for_restitution(e)).epsilon(1e-5));
      CHECK(hertz_restitution_for_damping(ce.damping_prefactor) == Approx(e).margin(1e-6));
    }
}

TEST_CASE("A sphere bouncing off a glued sphere sees an infinite-mass partner", "[dem][collision]")
{
  // Rough-base particles: m* = m and R* = r/2 in the Hertz law; the glued
  // sphere does not move, and its overlapping glued neighbour is ignored.
  const double r = 2.5e-3, v = 0.5;
  const double m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  for (const double e : {0.3, 0.98})
    {
      Material mat;
      mat.restitution = e;
      DemSystem sys(open_box(0.1), {mat}, SpringCoefficients{}, hertz(), quiet_settings(0.005));
      sys.add_fixed_particle(0, r, Vector3(r + 1e-5, 0, 0));
      sys.add_fixed_particle(0, r, Vector3(r + 1e-5, 1.99 * r, 0));
      sys.add_particle(0, r, Vector3(-r - 1e-5, 0, 0), Vector3(v, 0, 0));
      const Vector3 glued = sys.particles().x[0];
      double        t_in = -1, t_out = -1;
      while (t_out < 0 && sys.time() < 0.01)
        {
          sys.step();
          const bool touching = (sys.particles().x[2] - sys.particles().x[0]).norm() < 2 * r;
          if (touching && t_in < 0)
            t_in = sys.time();
          if (!touching && t_in > 0)
            t_out = sys.time();
        }
      CHECK(sys.particles().x[0] == glued);
      CHECK(sys.contacts().empty()); // the overlapping glued pair is not a contact
      CHECK(-sys.particles().v[2].x() / v == Approx(e).margin(2e-3));
      const double y_eff = 1.0 / (2 * (1 - 0.09) / mat.youngs_modulus);
      auto hertz_time = [&](double m_eff, double speed) {
        return 2.8683 * std::pow(m_eff * m_eff / (0.5 * r * y_eff * y_eff * speed), 0.2);
      };
      // At e = 0.98 damping lengthens the contact by O(ζ²) ~ 1e-5; counting
      // whole steps adds up to 2 dt = 1 %: allow 2 % against elastic Hertz.
      if (e == 0.98)
        CHECK((t_out - t_in) == Approx(hertz_time(m, v)).epsilon(0.02));
      // The automatic dt comes from the shortest contact: the species with
      // itself (m* = m/2) at the characteristic speed 1 m/s, not the glued one (m* = m).
      CHECK(sys.time_step() == Approx(0.005 * hertz_time(0.5 * m, 1.0)).epsilon(1e-12));
    }
}

TEST_CASE("Contact and Rayleigh times equal the values in params.txt", "[dem][timestep]")
{
  // The reference case's params.txt (docs/bench/liggghts.md): Hertz t_c at v = 0.5 m/s for a pair
  // (3.078037e-4 s) and a sphere on the wall (3.535737e-4 s); Rayleigh time
  // 9.675447e-5 s. params.txt uses the rounded constant 2.87, ours the exact
  // 2.8683 (0.059 % lower): rescaled, they agree to the 7 printed digits.
  const Material   glass;
  PairCoefficients c = mix(glass, glass, SpringCoefficients{});
  ContactModel     model({"hertz/material", "hertz/liggghts", "mindlin", "coulomb"});
  const double     r = 2.5e-3, m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  const double     rounding = 2.8683 / 2.87;
  CHECK(model.normal().contact_time(0.5 * m, 0.5 * r, c, 0.5) ==
        Approx(3.078037e-4 * rounding).epsilon(1e-6));
  CHECK(model.normal().contact_time(m, r, c, 0.5) == Approx(3.535737e-4 * rounding).epsilon(1e-6));
  CHECK(rayleigh_time(glass, r) == Approx(9.675447e-5).epsilon(1e-6));
}
