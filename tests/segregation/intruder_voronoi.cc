// The intruder's Voronoi figures (segregation/intruder_voronoi.h) on a
// simple cubic lattice, where every cell is a³ and φ is known exactly.
#include <granular/core/errors.h>
#include <granular/segregation/intruder_voronoi.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::segregation;

TEST_CASE("Intruder Voronoi figures on a cubic lattice", "[segregation][voronoi]")
{
  const double a = 2e-3, r = 0.8e-3;
  const int    n = 4;
  VoronoiBox   box;
  box.lower    = {{0, 0, 0}};
  box.upper    = {{n * a, n * a, n * a}};
  box.periodic = {{true, true, true}};
  std::vector<std::array<double, 3>> centres;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        centres.push_back({{(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}});
  const VoronoiTessellation t = voronoi_tessellation(box, centres, std::vector<double>(centres.size(), r));
  const double phi = 4.0 / 3.0 * M_PI * r * r * r / (a * a * a);
  const IntruderVoronoi v = intruder_voronoi(t, 21, 1.5 * a);
  CHECK(v.voronoi_volume == Approx(a * a * a).epsilon(1e-12));
  CHECK(v.intruder_fraction == Approx(phi).epsilon(1e-12));
  CHECK(v.shell_fraction == Approx(phi).epsilon(1e-12));
  CHECK(v.local_fraction == Approx(phi).epsilon(1e-12));
  // A region: the lower half of the box, the intruder excluded.
  CHECK(region_solid_fraction(t, [&](const std::array<double, 3> &c) { return c[2] < 0.5 * n * a; }, 21) ==
        Approx(phi).epsilon(1e-12));
  CHECK_THROWS_AS(region_solid_fraction(t, [](const std::array<double, 3> &) { return false; }, 0),
                  granular::InputError);
  CHECK_THROWS_AS(intruder_voronoi(t, centres.size(), a), granular::InputError);
}
