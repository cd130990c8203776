// Energy conservation of the elastic frictionless gas, and independence of
// the trajectory from the thread count.
#include "dem_gas.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::dem;
using namespace granular::dem::testing;

namespace
{
  /// Relative change of the total energy over 1e4 steps of an elastic,
  /// frictionless gas of 343 polydisperse spheres (solid fraction ~0.2).
  double energy_drift(const char *normal)
  {
    Material mat;
    mat.restitution = 1.0;
    mat.friction    = 0.0;
    // dt = t_c/200 (t_c at 1 m/s for Hertz, of the spring for Hooke): velocity
    // Verlet's energy error is O(dt^2) per contact, and 1e-6 over the ~1e4
    // contacts of the run needs about that (measured: t_c/50 gives 6e-6 for Hertz).
    DemSystemOptions set = quiet_settings(0.005);
    set.threads     = 2;
    DemSystem sys(periodic_box(0.045, true), {mat, mat}, SpringCoefficients{},
                  {normal, "none", "none", "coulomb"}, set);
    fill_gas(sys, 7, 0.045 / 7, 0.5);
    sys.run(1);
    const double e0          = sys.energy().total();
    double       elastic_max = 0;
    for (int s = 0; s < 10000; ++s)
      {
        sys.step();
        elastic_max = std::max(elastic_max, sys.energy().elastic);
      }
    const double e1 = sys.energy().total();
    INFO(normal << ": E0 = " << e0 << " J, E1 = " << e1 << " J, max elastic " << elastic_max
                << " J, " << sys.n_neighbor_builds() << " list builds");
    CHECK(elastic_max > 0.01 * e0);     // many contacts did happen
    CHECK(sys.n_neighbor_builds() > 2); // and the Verlet list was rebuilt
    return (e1 - e0) / e0;
  }
} // namespace

TEST_CASE("Energy drift < 1e-6 per 1e4 steps for e = 1, mu = 0 (Hertz)", "[dem][energy]")
{
  const double drift = energy_drift("hertz/material");
  INFO("relative drift " << drift); // measured -1.9e-7
  CHECK(std::abs(drift) < 1e-6);
}

TEST_CASE("Energy drift of the Hooke gas stays below 5e-6 per 1e4 steps", "[dem][energy]")
{
  // The Hooke force has a kink at first touch (dF/dδ jumps from 0 to k_n),
  // which makes each contact's Verlet error several times larger than for
  // the smooth Hertz law at the same dt: measured 9e-7, bound 5e-6.
  const double drift = energy_drift("hooke");
  INFO("relative drift " << drift);
  CHECK(std::abs(drift) < 5e-6);
}

TEST_CASE("Trajectories are identical on 1 and 2 threads", "[dem][threads]")
{
  auto run = [](unsigned threads) {
    Material a, b;
    b.density     = 6000; // second species: heavy (thesis fingering bed)
    b.restitution = 0.3;
    DemSystemOptions set;
    set.threads            = threads;
    set.time_step_fraction = 0.08; // coarse (t_c/12) so that the bed settles within 4000 steps
    DemSystem sys(periodic_box(0.04, false), {a, b}, SpringCoefficients{},
                  {"hertz/material", "hertz/liggghts", "mindlin", "coulomb"}, set);
    sys.add_wall(PlaneWall{});
    PlaneWall lid;
    lid.point  = Vector3(0, 0, 0.04);
    lid.normal = -Vector3::UnitZ();
    lid.motion = PlaneWall::Motion::vibrated;
    lid.amplitude = 1e-3;
    lid.frequency = 50;
    sys.add_wall(lid);
    fill_gas(sys, 6, 0.04 / 6, 0.5);
    sys.run(4000);
    return std::make_pair(sys.particles(), sys.contacts().size());
  };
  const auto [one, n_contacts] = run(1);
  const auto two               = run(2).first;
  double max_dx = 0, max_dv = 0, max_dw = 0;
  for (std::size_t i = 0; i < one.size(); ++i)
    {
      max_dx = std::max(max_dx, (one.x[i] - two.x[i]).norm());
      max_dv = std::max(max_dv, (one.v[i] - two.v[i]).norm());
      max_dw = std::max(max_dw, (one.omega[i] - two.omega[i]).norm());
    }
  INFO("max |dx| " << max_dx << " m, |dv| " << max_dv << " m/s, |dw| " << max_dw << " rad/s");
  CHECK(n_contacts > 50); // a dense, colliding state, not a trivial one
  // Each pair force and each per-particle sum is computed in the same order
  // for any thread count, so the results are bitwise equal.
  CHECK(max_dx == 0.0);
  CHECK(max_dv == 0.0);
  CHECK(max_dw == 0.0);
}
