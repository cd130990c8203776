// heavy_fraction_field: binning, empty cells, the cell-centre grid, and the
// resolution of an interface found from binned points.
#include <granular/analysis/grid_field.h>
#include <granular/analysis/interface.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace granular::analysis;

TEST_CASE("heavy_fraction_field weighs the points of every cell")
{
  // Box [0, 2] x [0, 1] in 2 x 2 cells of 1 x 0.5.
  const std::vector<TaggedPoint> points = {
    {0.2, 0.1, 1.0, true},  {0.7, 0.3, 3.0, false}, // cell (0,0): 1/(1+3)
    {1.5, 0.2, 2.0, true},                          // cell (1,0): 1
    {0.5, 0.9, 0.0, true},                          // cell (0,1): weight 0 only -> empty
    {2.0, 1.0, 1.0, false},                         // upper corner: cell (1,1): 0
    {2.5, 0.5, 1.0, true},  {1.0, -0.1, 1.0, true}, // outside: ignored
  };
  const GridField f = heavy_fraction_field(points, 0, 2, 2, 0, 1, 2);
  CHECK(f.nx == 2);
  CHECK(f.nz == 2);
  CHECK(f.x_sampling == Sampling::cell_centres);
  CHECK(f.x0 == Approx(0.5));
  CHECK(f.dx == Approx(1.0));
  CHECK(f.z0 == Approx(0.25));
  CHECK(f.dz == Approx(0.5));
  CHECK(f.at(0, 0) == Approx(0.25).epsilon(1e-15));
  CHECK(f.at(1, 0) == 1.0);
  CHECK(f.at(0, 1) == empty_cell);
  CHECK(f.at(1, 1) == 0.0);
  CHECK_THROWS_AS(f.at(2, 0), granular::InputError);
}

TEST_CASE("heavy_fraction_field rejects bad boxes and points")
{
  using granular::InputError;
  const std::vector<TaggedPoint> ok = {{0.5, 0.5, 1.0, true}};
  CHECK_THROWS_AS(heavy_fraction_field(ok, 0, 1, 0, 0, 1, 4), InputError);
  CHECK_THROWS_AS(heavy_fraction_field(ok, 0, 1, 4, 0, 1, 0), InputError);
  CHECK_THROWS_AS(heavy_fraction_field(ok, 1, 1, 4, 0, 1, 4), InputError);
  CHECK_THROWS_AS(heavy_fraction_field(ok, 0, 1, 4, 0, NAN, 4), InputError);
  CHECK_THROWS_AS(heavy_fraction_field({{0.5, 0.5, -1.0, true}}, 0, 1, 4, 0, 1, 4), InputError);
  CHECK_THROWS_AS(heavy_fraction_field({{NAN, 0.5, 1.0, true}}, 0, 1, 4, 0, 1, 4), InputError);
}

TEST_CASE("a flat interface binned from dense points is found within (3/2 - sqrt 2) dz")
{
  // A flat interface at δ from a cell centre (|δ| ≤ dz/2) leaves that cell a
  // heavy fraction 1/2 − δ/dz between a light (0) and a heavy (1) neighbour;
  // interpolating the 0.5 crossing between the centres then misses by
  // dz (1 − |δ|/dz − 1/(1 + 2|δ|/dz)), at most (3/2 − √2) dz = 0.0858 dz
  // (at |δ| = (√2 − 1) dz/2). The points are a regular lattice of 1000 per
  // cell, so the fraction is exact to 1/1000 (a further ≤ 2 dz/1000). A flat
  // interface needs one point per cell across.
  const double dz = 0.01, bound = (1.5 - std::sqrt(2.0)) * dz + 2 * dz / 1000;
  double       worst = 0;
  for (double h = 0.0300; h < 0.0400; h += 0.0001)
    {
      std::vector<TaggedPoint> points;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 7000; ++b)
          {
            const double x = (a + 0.5) * 0.01, z = (b + 0.5) * 0.07 / 7000;
            points.push_back({x, z, 1.0, z > h});
          }
      const InterfaceProfile p = extract_interface(points, 0, 0.02, 2, 0, 0.07, 7);
      for (double z : p.z)
        worst = std::max(worst, std::abs(z - h));
    }
  CHECK(worst <= bound);
  CHECK(worst >= 0.99 * (1.5 - std::sqrt(2.0)) * dz); // the bound is reached: it is the bias itself
}
