// The series reductions the scenes report: mean and largest relative deviation.
#include <granular/analysis/series_statistics.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace granular::analysis;

TEST_CASE("mean and largest relative deviation of a series")
{
  const std::vector<double> x = {0.9, 1.05, 1.2, 0.95};
  CHECK(mean(x) == Approx(1.025).epsilon(1e-15));
  CHECK(mean({}) == 0.0);
  // |1.2 − 1| / 2 is the largest.
  CHECK(max_relative_deviation(x, 1.0, 2.0) == Approx(0.1).epsilon(1e-14));
  CHECK(max_relative_deviation({}, 1.0, 2.0) == 0.0);
  // A NaN sample must not read as an exact field (std::max would drop it).
  std::vector<double> broken = x;
  broken[1]                  = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(max_relative_deviation(broken, 1.0, 1.0)));
}

TEST_CASE("profile difference: trapezoidal RMS and largest magnitude")
{
  // e = z on [0, 1] at 11 points: the trapezoidal ∫ z² dz is 0.335 (exact 1/3).
  std::vector<double> a, b;
  for (int i = 0; i <= 10; ++i)
    a.push_back(0.1 * i + 2.0), b.push_back(2.0);
  const ProfileDifference d = profile_difference(a, b, 0.1, 1.0);
  CHECK(d.rms == Approx(std::sqrt(0.335)).epsilon(1e-12));
  CHECK(d.max == Approx(1.0).epsilon(1e-12));
  CHECK_THROWS_AS(profile_difference(a, {1.0}, 0.1, 1.0), granular::InputError);
}
