// fit_line against hand-computed least squares.
#include <granular/analysis/linear_fit.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace granular::analysis;

TEST_CASE("fit_line reproduces an exact line with zero slope error")
{
  std::vector<double> x, y;
  for (int i = 0; i < 7; ++i)
    {
      x.push_back(10.0 + 0.1 * i); // offset abscissae: the centred sums must not cancel
      y.push_back(2.0 + 3.0 * x.back());
    }
  const LineFit f = fit_line(x, y);
  CHECK(f.slope == Approx(3.0).epsilon(1e-12));
  CHECK(f.intercept == Approx(2.0).epsilon(1e-11));
  CHECK(f.slope_error < 1e-12);
  CHECK(f.r_squared == Approx(1.0).epsilon(1e-14));
  CHECK(f.n == 7);
}

TEST_CASE("fit_line on x = 1..5 and y = 2 4 5 4 5 gives the hand-computed fit")
{
  // x̄ = 3, ȳ = 4, Sxx = 10, Sxy = 6, Syy = 6: slope 0.6, intercept 2.2,
  // residuals -0.8 0.6 1 -0.6 -0.2, SSE = 2.4, se = sqrt(2.4/3/10), R² = 0.6.
  const LineFit f = fit_line({1, 2, 3, 4, 5}, {2, 4, 5, 4, 5});
  CHECK(f.slope == Approx(0.6).epsilon(1e-14));
  CHECK(f.intercept == Approx(2.2).epsilon(1e-14));
  CHECK(f.residual_sum_of_squares == Approx(2.4).epsilon(1e-14));
  CHECK(f.slope_error == Approx(std::sqrt(0.08)).epsilon(1e-14));
  CHECK(f.r_squared == Approx(0.6).epsilon(1e-14));
}

TEST_CASE("fit_line rejects unusable input")
{
  using granular::InputError;
  CHECK_THROWS_AS(fit_line({1, 2}, {1}), InputError);
  CHECK_THROWS_AS(fit_line({1}, {1}), InputError);
  CHECK_THROWS_AS(fit_line({2, 2, 2}, {1, 2, 3}), InputError);
  CHECK_THROWS_AS(fit_line({1, 2, NAN}, {1, 2, 3}), InputError);
}
