// Koch–Hill gas drag: its limits, its use as a DemSystem external force
// (a falling sphere reaches the terminal velocity the correlation implies),
// and the minimum fluidization balance.
#include "dem_test_setup.h"

#include <granular/core/errors.h>
#include <granular/dem/koch_hill_drag.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::dem;

TEST_CASE("Koch-Hill drag reduces to Stokes drag in a dilute bed at low Re", "[dem][drag]")
{
  // φ → 0: F0 → 1 (the sqrt(φ/2) term is 2e-6 at φ = 1e-12); Re = 1.2 · 1e-6
  // · 1e-3 / 1.8e-5 = 7e-5 adds ½ F3 Re = 3e-6. Bound 1e-5 relative.
  const GasProperties air;
  const double        d = 1e-3, w = 1e-6;
  const Vector3       f = koch_hill_drag(d, Vector3::Zero(), Vector3(0, 0, w), 1e-12, air);
  CHECK(f.z() == Approx(3 * M_PI * air.viscosity * d * w).epsilon(1e-5));
  CHECK(f.x() == 0.0);
  CHECK(koch_hill_f0(0.0) == 1.0);
  CHECK(koch_hill_f3(0.0) == Approx(0.0673 + 0.0232).epsilon(1e-15));
  // The force opposes the slip: a particle faster than the gas is braked.
  CHECK(koch_hill_drag(d, Vector3(0, 0, 1), Vector3::Zero(), 0.3, air).z() < 0);
}

TEST_CASE("Koch-Hill F0 branches meet at phi = 0.4 and F0, F3 have their dense values", "[dem][drag]")
{
  // The dilute fit (Eq. 2.23, φ < 0.4) and the dense 10 φ/ε³ meet within
  // about 1 % at φ = 0.4 (18.33 vs 18.52): a wrong coefficient in either
  // branch opens that gap by far more. Dense values by hand: F0(0.6) =
  // 6/0.064 = 93.75, F3(0.6) = 0.0673 + 0.1272 + 0.0232/0.4⁵ = 2.460125.
  const double below = koch_hill_f0(0.4 - 1e-12), above = koch_hill_f0(0.4);
  CHECK(below == Approx(18.33).epsilon(1e-3));
  CHECK(above == Approx(10 * 0.4 / 0.216).epsilon(1e-14));
  CHECK(std::abs(above / below - 1) < 0.015);
  CHECK(koch_hill_f0(0.6) == Approx(93.75).epsilon(1e-14));
  CHECK(koch_hill_f3(0.6) == Approx(2.460125).epsilon(1e-12));
  CHECK_THROWS_AS(koch_hill_f0(1.0), InputError);
  CHECK_THROWS_AS(koch_hill_f3(-0.1), InputError);
}

TEST_CASE("A sphere falling through still gas reaches the Koch-Hill terminal velocity", "[dem][drag]")
{
  // m g = V (a + b v) v at the terminal speed v_t. At a constant velocity
  // any consistent integrator is at rest exactly where the force balances,
  // so the only error is the transient, e^-40 after 40 relaxation times
  // τ = m/(V a): bound 1e-6 relative. A drag with the wrong sign or scale
  // runs away or settles elsewhere.
  const double        d = 1e-3, rho_p = 2500, g = 9.81, phi = 0.2;
  GasProperties       air;
  air.viscosity = 1e-2; // a viscous "gas": τ = 4 ms, so the run is short
  UniformGasFlow flow;
  flow.gas            = air;
  flow.solid_fraction = phi;

  DemSystemOptions set;
  set.gravity   = Vector3(0, 0, -g);
  set.time_step = 4e-6; // τ/1000
  Domain dom    = granular::dem::testing::open_box(1e3);
  DemSystem sys(dom, {Material{}}, SpringCoefficients{}, granular::dem::testing::lsd(), set);
  sys.set_external_force(make_koch_hill_drag(flow));
  sys.add_particle(0, d / 2, Vector3::Zero());

  // Terminal speed from the force itself: bisection on f(v) = drag − m g.
  const double m = rho_p * M_PI * d * d * d / 6;
  double       lo = 0, hi = 10;
  for (int k = 0; k < 200; ++k)
    {
      const double v = 0.5 * (lo + hi);
      (koch_hill_drag(d, Vector3(0, 0, -v), Vector3::Zero(), phi, air).z() < m * g ? lo : hi) = v;
    }
  const double v_t = 0.5 * (lo + hi);
  const double tau = m / (M_PI * d * d * d / 6 * 18 * air.viscosity * 0.64 / (d * d) * koch_hill_f0(phi));
  while (sys.time() < 40 * tau)
    sys.step();
  CHECK(-sys.particles().v[0].z() == Approx(v_t).epsilon(1e-6));
}

TEST_CASE("At the minimum fluidization velocity the drag carries the buoyant weight", "[dem][drag]")
{
  // Thesis fingering media in air at the bed's φ = 0.6 (hand estimate from
  // the quadratic: light 1.67 m/s, heavy 2.09 m/s).
  const GasProperties air;
  struct Medium
  {
    double d, rho, expected;
  };
  for (const Medium m : {Medium{1.70e-3, 2500, 1.67}, Medium{1.16e-3, 6000, 2.09}})
    {
      const double U = minimum_fluidization_velocity(m.d, m.rho, 0.6, 9.81, air);
      const Vector3 f = koch_hill_drag(m.d, Vector3::Zero(), Vector3(0, 0, U / 0.4), 0.6, air);
      const double  V = M_PI * std::pow(m.d, 3) / 6;
      CHECK(f.z() == Approx((m.rho - air.density) * 9.81 * V).epsilon(1e-12));
      CHECK(U == Approx(m.expected).epsilon(0.01));
    }
  CHECK_THROWS_AS(minimum_fluidization_velocity(1e-3, 1.0, 0.6, 9.81, air), InputError);
}
