// Dimension = 2: spheres confined to the plane z = 0 through the same code.
#include "dem_test_setup.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace granular::dem;

TEST_CASE("A 2D frictional gas stays in its plane and conserves momentum", "[dem][2d]")
{
  Domain d;
  d.lo       = Vector3(0, 0, -0.01);
  d.hi       = Vector3(0.06, 0.06, 0.01);
  d.periodic = {{true, true, false}};
  DemSystemOptions set;
  set.dimension = 2;
  set.gravity   = Vector3::Zero();
  set.threads   = 2;
  DemSystem sys(d, {Material{}}, SpringCoefficients{}, {}, set); // Hertz + Mindlin + Coulomb
  std::mt19937                           rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      sys.add_particle(0, 2.5e-3 * (1 + 0.1 * u(rng)),
                       Vector3(0.006 * (i + 0.5), 0.006 * (j + 0.5), 0), Vector3(u(rng), u(rng), 0),
                       Vector3(0, 0, 200 * u(rng)));
  auto momentum = [&] {
    Vector3 m = Vector3::Zero();
    for (std::size_t i = 0; i < sys.particles().size(); ++i)
      m += sys.particles().mass[i] * sys.particles().v[i];
    return m;
  };
  const Vector3 p0 = momentum();
  const double  e0 = sys.energy().total();
  sys.run(5000);
  double off_plane = 0;
  for (std::size_t i = 0; i < sys.particles().size(); ++i)
    off_plane = std::max({off_plane, std::abs(sys.particles().x[i].z()),
                          std::abs(sys.particles().v[i].z()), std::abs(sys.particles().omega[i].x()),
                          std::abs(sys.particles().omega[i].y())});
  CHECK(off_plane == 0.0);
  // Pair forces are equal and opposite: momentum changes by round-off only.
  CHECK((momentum() - p0).norm() < 1e-12 * p0.norm() + 1e-18);
  // e = 0.88 with friction: energy is dissipated, never created.
  CHECK(sys.energy().total() < 0.9 * e0);
}
