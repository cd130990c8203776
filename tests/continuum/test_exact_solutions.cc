// Exact solutions against an independent computation: at each height the
// shear rate is found by root-bracketing the viscosity law itself
// (η(γ̇, P) γ̇ = τ(z) from the momentum balance), then integrated with
// adaptive Simpson quadrature. No closed-form profile is used.

#include "root_and_quadrature.h"

#include <granular/core/errors.h>
#include <granular/rheology/bingham.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/mu_of_i.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::rheology;
using namespace granular::continuum;
using granular::continuum::testing::bisect;
using granular::continuum::testing::integrate;
using Catch::Matchers::Contains;

namespace
{
  /// γ̇ with η(γ̇, P) γ̇ = τ, from the law (τ(γ̇) is increasing for all laws here).
  double rate_for_stress(const ViscosityLaw &law, double tau, double P, double hi)
  {
    if (tau <= 0.0)
      return 0.0;
    return bisect([&](double s) { return law.evaluate({s, P}).eta * s - tau; }, 0.0, hi);
  }

  Regularization tiny_bercovier_engelman()
  {
    // ε = 1e-10 1/s: relative stress error ε²/2γ̇² < 1e-12 wherever γ̇ > 1e-4,
    // i.e. everywhere but a layer of negligible thickness at the surface.
    Regularization r;
    r.type    = RegularizationType::bercovier_engelman;
    r.epsilon = 1e-10;
    return r;
  }
} // namespace

namespace
{
  /// Glass beads with a negligible pressure floor: the default 0.01 Pa would
  /// make the law creep in the top 8e-7 m, a relative 7e-7 of u(h).
  MuOfIParameters without_floor()
  {
    MuOfIParameters p;
    p.pressure_floor = 1e-12;
    return p;
  }
} // namespace

TEST_CASE("Bagnold profile equals the integrated mu(I) momentum balance", "[rheology][exact][bagnold]")
{
  const MuOfIParameters prm = without_floor();
  const MuOfI           law(prm, tiny_bercovier_engelman());
  ChuteGeometry         geo;
  geo.depth = 0.02;
  for (double theta_deg : {21.5, 24.0, 28.0, 32.0})
    {
      geo.angle = theta_deg * M_PI / 180;
      const BagnoldProfile exact(prm, geo);
      REQUIRE(exact.flowing());
      const double rho_phi_g = geo.solid_fraction * prm.grain_density * geo.gravity;
      // Stresses of the momentum balance, written out independently of the class.
      auto rate = [&](double z) {
        const double zeta = geo.depth - z;
        return rate_for_stress(law, rho_phi_g * std::sin(geo.angle) * zeta,
                               rho_phi_g * std::cos(geo.angle) * zeta, 1e6);
      };
      const double u_h = exact.surface_velocity();
      for (double f : {0.1, 0.5, 0.9, 1.0})
        {
          const double z       = f * geo.depth;
          const double numeric = integrate(rate, 0.0, z, 1e-11 * u_h);
          INFO("theta = " << theta_deg << " deg, z/h = " << f);
          // Quadrature 1e-11 u_h, bisection 1e-15, regularisation < 1e-12.
          CHECK(exact.velocity(z) == Approx(numeric).margin(1e-9 * u_h).epsilon(0));
        }
      const double mean = integrate([&](double z) { return exact.velocity(z); }, 0.0, geo.depth, 1e-12 * u_h) / geo.depth;
      CHECK(exact.mean_velocity() == Approx(mean).epsilon(1e-9));
      // Uniform I: the law evaluated at the exact shear rate gives μ = tan θ.
      const double z = 0.3 * geo.depth;
      CHECK(law.evaluate({exact.shear_rate(z), exact.pressure(z)}).eta * exact.shear_rate(z) ==
            Approx(exact.shear_stress(z)).epsilon(1e-12));
    }
}

TEST_CASE("Bagnold profile of the Barker-Gray law equals its integrated momentum balance", "[rheology][exact][bagnold]")
{
  Regularization reg;
  reg.type    = RegularizationType::barker_gray;
  reg.eta_max = 1e300; // no cap: the friction law alone sets the flowing state
  const MuOfI   law(without_floor(), reg);
  ChuteGeometry geo;
  // 15° and 21° lie in the regularised range (tan θ < μ(I_1^N) = 0.397), 24° above it.
  for (double theta_deg : {15.0, 21.0, 24.0})
    {
      geo.angle = theta_deg * M_PI / 180;
      const BagnoldProfile exact(law, geo);
      REQUIRE(exact.flowing()); // no static state: μ → 0 as I → 0
      const double rho_phi_g = geo.solid_fraction * law.parameters().grain_density * geo.gravity;
      auto rate = [&](double z) {
        const double zeta = geo.depth - z;
        return rate_for_stress(law, rho_phi_g * std::sin(geo.angle) * zeta, rho_phi_g * std::cos(geo.angle) * zeta, 1e6);
      };
      const double u_h = exact.surface_velocity();
      INFO("theta = " << theta_deg << " deg, I = " << exact.inertial_number());
      CHECK(u_h == Approx(integrate(rate, 0.0, geo.depth, 1e-11 * u_h)).epsilon(1e-8));
    }
}

TEST_CASE("Bagnold profile: static below arctan mu_s, no steady flow above arctan mu_2", "[rheology][exact][bagnold]")
{
  const MuOfIParameters prm;
  ChuteGeometry         geo;
  geo.angle = std::atan(prm.mu_s) * (1 - 1e-9);
  const BagnoldProfile still(prm, geo);
  CHECK_FALSE(still.flowing());
  CHECK(still.velocity(geo.depth) == 0.0);
  // Just above arctan μ_s: I(θ) ≈ I_0 δ/(μ_2 − μ_s) for tan θ = μ_s + δ.
  geo.angle = std::atan(prm.mu_s + 1e-9);
  CHECK(BagnoldProfile(prm, geo).inertial_number() == Approx(prm.I_0 * 1e-9 / (prm.mu_2 - prm.mu_s)).epsilon(1e-6));
  geo.angle = std::atan(prm.mu_2);
  CHECK_THROWS_AS(BagnoldProfile(prm, geo), NumericalFailure);
  geo.angle = 0.7;
  CHECK_THROWS_WITH(BagnoldProfile(prm, geo), Contains("no steady flow exists"));
}

TEST_CASE("plane shear at imposed pressure: uniform I, tau = mu(I) P, phi(I)", "[rheology][exact][plane-shear]")
{
  const MuOfIParameters prm;
  const LinearDilatancy phi(0.6, 0.2, 0.5);
  const MuOfI           law(prm, tiny_bercovier_engelman());
  for (double P : {10.0, 1e3, 1e5})
    for (double rate : {0.1, 10.0, 1000.0})
      {
        const PlaneShearState st = plane_shear(prm, phi, P, rate);
        // The law at the same state carries the same stress.
        CHECK(law.evaluate({rate, P}).eta * rate == Approx(st.shear_stress).epsilon(1e-12));
        // Eq. 6.13 written out and the linear φ(I).
        const double I = rate * prm.grain_diameter * std::sqrt(prm.grain_density / P);
        CHECK(st.inertial_number == Approx(I).epsilon(1e-14));
        CHECK(st.solid_fraction == Approx(std::max(0.6 - 0.2 * I, 0.5)).epsilon(1e-14));
        CHECK(st.friction == Approx(st.shear_stress / P).epsilon(1e-14));
      }
  CHECK_THROWS_AS(plane_shear(prm, phi, 0.0, 1.0), InputError);
}

TEST_CASE("Bingham and Newtonian plane Poiseuille flow equal the integrated momentum balance",
          "[rheology][exact][poiseuille]")
{
  const double H = 0.05, G = 400.0, mu_p = 0.8;
  for (double tau_y : {0.0, 1.0, 10.0, 19.0})
    {
      const BinghamPoiseuille exact(H, G, tau_y, mu_p);
      const Bingham           law(tau_y, mu_p, tiny_bercovier_engelman());
      auto rate = [&](double y) { return rate_for_stress(law, G * y, 0.0, 1e6); };
      const double u_max = exact.velocity(0.0);
      INFO("tau_y = " << tau_y << ", Bingham number = " << exact.bingham_number());
      REQUIRE(u_max > 0.0);
      for (double f : {0.0, 0.1, 0.3, 0.6, 0.95})
        {
          const double y = f * H;
          // u(y) = ∫_y^H γ̇ dy' with u(H) = 0. Inside the plug the regularised law
          // creeps at γ̇ = ε τ/sqrt(τ_y² − τ²), which integrates to ε y_0 exactly;
          // on top, quadrature and bisection leave < 1e-9 u_max.
          const double creep = tiny_bercovier_engelman().epsilon * exact.plug_half_width();
          CHECK(exact.velocity(y) ==
                Approx(integrate(rate, y, H, 1e-12 * u_max)).margin(1e-9 * u_max + creep).epsilon(0));
          CHECK(exact.velocity(-y) == exact.velocity(y));
        }
      CHECK(exact.plug_half_width() == Approx(tau_y / G).epsilon(1e-15));
      const double q = integrate([&](double y) { return exact.velocity(y); }, -H, H, 1e-13 * u_max * H);
      CHECK(exact.flow_rate() == Approx(q).epsilon(1e-10));
      if (tau_y == 0.0)
        CHECK(newtonian_poiseuille_velocity(H, G, mu_p, 0.02) == Approx(exact.velocity(0.02)).epsilon(1e-14));
    }
  // y_0 ≥ H: the yield stress holds the pressure gradient, no flow.
  CHECK_FALSE(BinghamPoiseuille(H, G, G * H, mu_p).flowing());
  CHECK(BinghamPoiseuille(H, G, G * H, mu_p).velocity(0.0) == 0.0);
}

TEST_CASE("Newtonian start-up series: initial rest, steady limit, and the PDE residual", "[rheology][exact][startup]")
{
  ChuteGeometry geo;
  const double  rho = 2450.0, eta = 1.95;
  const double  nu = eta / (geo.solid_fraction * rho), h = geo.depth;
  const double  steady_top = geo.gravity * std::sin(geo.angle) * h * h / (2 * nu);
  CHECK(newtonian_startup_velocity(geo, rho, eta, h, 0.0) == 0.0);
  CHECK(newtonian_startup_velocity(geo, rho, eta, h, 1e-9) == Approx(0.0).margin(1e-6 * steady_top).epsilon(0));
  CHECK(newtonian_startup_velocity(geo, rho, eta, h, 100 * h * h / nu) == Approx(steady_top).epsilon(1e-12));
  // Early on the bulk accelerates freely: u(h, t) ≈ g sinθ t before diffusion reaches the top.
  const double t_early = 1e-3 * h * h / nu;
  CHECK(newtonian_startup_velocity(geo, rho, eta, h, t_early) ==
        Approx(geo.gravity * std::sin(geo.angle) * t_early).epsilon(1e-10));
  // ∂u/∂t = ν ∂²u/∂z² + g sinθ by second differences (step 1e-4 h, 1e-4 t):
  // truncation ~1e-8 relative, round-off 1e-16/1e-8 ≈ 1e-8 of u/t.
  const double t = 0.05 * h * h / nu, z = 0.4 * h, dz = 1e-4 * h, dt = 1e-4 * t;
  auto         u = [&](double zz, double tt) { return newtonian_startup_velocity(geo, rho, eta, zz, tt); };
  const double u_t  = (u(z, t + dt) - u(z, t - dt)) / (2 * dt);
  const double u_zz = (u(z + dz, t) - 2 * u(z, t) + u(z - dz, t)) / (dz * dz);
  CHECK(u_t == Approx(nu * u_zz + geo.gravity * std::sin(geo.angle)).epsilon(1e-5));
}
