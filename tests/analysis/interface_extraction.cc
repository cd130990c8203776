// extract_interface: a smooth contour against the interpolation error bound,
// the first-crossing rule, empty cells, the no-crossing rule, wall margins.
#include <granular/analysis/interface.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace granular::analysis;

namespace
{
  // One column of nz values, bottom first, at z_j = j (dz = 1 m).
  GridField column(const std::vector<double> &values)
  {
    GridField f;
    f.dx = f.dz = 1.0;
    f.nx        = 1;
    f.nz        = values.size();
    f.values    = values;
    return f;
  }

  double crossing(const std::vector<double> &values)
  {
    return extract_interface(column(values)).z.at(0);
  }
} // namespace

TEST_CASE("extract_interface follows a tanh contour to the linear-interpolation bound")
{
  // c = (1 + tanh((z − h(x))/w))/2, h = 0.05 + 0.01 cos(2πx/0.1) on nodes
  // dx = 2.5 mm, dz = 1 mm, w = 2 dz. The columns are exact in x, so the only
  // error is the linear interpolation in z between the two bracketing nodes
  // (both within dz of the interface): the interpolant misses c by at most
  // dz²/8 max|c''|, which moves the crossing by at most that over min c',
  // extrema taken over |z − h| ≤ dz: 0.058 dz here.
  const double dz = 1e-3, w = 2 * dz, lambda = 0.1;
  auto         h  = [&](double x) { return 0.05 + 0.01 * std::cos(2 * M_PI * x / lambda); };
  GridField    f;
  f.dx = 2.5e-3;
  f.dz = dz;
  f.nx = 81;
  f.nz = 101;
  for (std::size_t j = 0; j < f.nz; ++j)
    for (std::size_t i = 0; i < f.nx; ++i)
      f.values.push_back(0.5 * (1 + std::tanh((f.z(j) - h(f.x(i))) / w)));

  double max_c2 = 0, min_c1 = 1e300;
  for (double s = -dz; s <= dz; s += dz / 1000)
    {
      const double u = s / w, sech2 = 1 / (std::cosh(u) * std::cosh(u));
      max_c2 = std::max(max_c2, std::abs(sech2 * std::tanh(u)) / (w * w));
      min_c1 = std::min(min_c1, 0.5 * sech2 / w);
    }
  const double bound = dz * dz / 8 * max_c2 / min_c1;
  CHECK(bound == Approx(0.0578 * dz).epsilon(2e-3));

  const InterfaceProfile p = extract_interface(f);
  REQUIRE(p.x.size() == 81);
  CHECK(p.sampling == Sampling::nodes);
  double worst = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    worst = std::max(worst, std::abs(p.z[i] - h(p.x[i])));
  CHECK(worst <= bound);
}

TEST_CASE("extract_interface takes the first crossing from below in a folded column")
{
  // Light, heavy finger, light pocket, heavy: the lowest crossing is between
  // z = 1 (0.2) and z = 2 (0.8), at 1 + 0.3/0.6.
  CHECK(crossing({0, 0.2, 0.8, 1, 1, 0.3, 0, 0.9, 1}) == Approx(1.5).epsilon(1e-15));
  // A crossing at exactly the level sits on that sample.
  CHECK(crossing({0, 0.5, 1}) == Approx(1.0).epsilon(1e-15));
  // Another level.
  CHECK(extract_interface(column({0, 0.2, 0.8, 1}), 0.35).z.at(0) == Approx(1.25).epsilon(1e-15));
}

TEST_CASE("extract_interface bridges empty cells and handles columns without a crossing")
{
  // Empty cells (−1) are skipped: 0 at z = 0 and 1 at z = 3 bracket the level.
  CHECK(crossing({0, -1, -1, 1}) == Approx(1.5).epsilon(1e-15));
  CHECK(crossing({-1, 0.1, -1, 0.7}) == Approx(1 + 2 * 0.4 / 0.6).epsilon(1e-15));
  // Heavy from the lowest non-empty sample up: that sample's z.
  CHECK(crossing({-1, 0.7, 1, 1}) == 1.0);
  // Light up to the highest non-empty sample: that sample's z.
  CHECK(crossing({0, 0.1, 0.2, -1}) == 2.0);
  CHECK_THROWS_AS(crossing({-1, -1, -1}), granular::InputError);
}

TEST_CASE("extract_interface leaves out the columns within the wall margin")
{
  GridField f;
  f.x0 = 0.1;
  f.dx = 0.01;
  f.dz = 1.0;
  f.nx = 11; // x = 0.10 .. 0.20
  f.nz = 2;
  f.values.assign(22, 0.0);
  std::fill(f.values.begin() + 11, f.values.end(), 1.0);
  const InterfaceProfile p = extract_interface(f, 0.5, 0.02);
  REQUIRE(p.x.size() == 7); // x = 0.12 .. 0.18: the columns at exactly the margin stay
  CHECK(p.x.front() == Approx(0.12));
  CHECK(p.x.back() == Approx(0.18));
  CHECK(p.z.front() == Approx(0.5));
  CHECK(extract_interface(f, 0.5, 0.05).x.size() == 1);
  CHECK_THROWS_AS(extract_interface(f, 0.5, 0.051), granular::InputError);
}

TEST_CASE("extract_interface rejects bad fields and arguments")
{
  using granular::InputError;
  const GridField ok = column({0, 1});
  CHECK_THROWS_AS(extract_interface(ok, 0.0), InputError);
  CHECK_THROWS_AS(extract_interface(ok, 1.0), InputError);
  CHECK_THROWS_AS(extract_interface(ok, 0.5, -1e-3), InputError);
  GridField short_values = ok;
  short_values.values.pop_back();
  CHECK_THROWS_AS(extract_interface(short_values), InputError);
  GridField no_dz = ok;
  no_dz.dz        = 0;
  CHECK_THROWS_AS(extract_interface(no_dz), InputError);
  CHECK_THROWS_AS(crossing({0, NAN, 1}), InputError);
}
