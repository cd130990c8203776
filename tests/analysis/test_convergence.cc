// Observed orders of a refinement study (convergence.h).
#include <granular/analysis/convergence.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>

using granular::analysis::observed_orders;

TEST_CASE("observed_orders: p of e = C h^p, zero where undefined", "[analysis][convergence]")
{
  const std::vector<double> h{0.1, 0.05, 0.025, 0.01};
  std::vector<double>       e;
  for (const double x : h)
    e.push_back(3.0 * std::pow(x, 1.5));
  const auto p = observed_orders(h, e);
  REQUIRE(p.size() == 4);
  CHECK(p[0] == 0.0);
  for (std::size_t k = 1; k < 4; ++k)
    CHECK(p[k] == Approx(1.5).epsilon(1e-12));
  // Halving h: the log2 of the error ratio.
  CHECK(observed_orders({1.0, 0.5}, {0.8, 0.1})[1] == Approx(3.0).epsilon(1e-14));
  // A zero error or an unchanged h gives no order.
  const auto q = observed_orders({1.0, 0.5, 0.5, 0.25}, {1.0, 0.0, 0.3, 0.1});
  CHECK(q[1] == 0.0);
  CHECK(q[2] == 0.0);
  CHECK(q[3] == Approx(std::log2(3.0)).epsilon(1e-14));
  CHECK_THROWS_AS(observed_orders({1.0}, {1.0, 2.0}), granular::InputError);
}
