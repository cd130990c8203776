// FlowSeries (flow_series.h): the detector of steady_state.h on U(t) and
// KE(t) together.
#include <granular/calibration/flow_series.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace granular::calibration;

TEST_CASE("FlowSeries is steady when both series are, from the later start", "[calibration][steady]")
{
  FlowSeries s;
  // U settles at once, KE after a decaying transient, both with white noise
  // (fixed seed).
  std::mt19937_64                  rng(5);
  std::normal_distribution<double> noise(0.0, 1e-2);
  for (int k = 0; k < 400; ++k)
    {
      const double t = 0.1 * k;
      s.add(t, 1.0 + noise(rng), 0.5 + 0.4 * std::exp(-t / 3.0) + noise(rng));
    }
  REQUIRE(s.is_steady());
  CHECK(s.velocity.steady);
  CHECK(s.energy.steady);
  CHECK(s.steady_start() == std::max(s.velocity.start_time, s.energy.start_time));
  CHECK(s.energy.start_time > s.velocity.start_time);
  CHECK(s.velocity.mean == Approx(1.0).epsilon(5e-3));

  // A velocity that keeps growing is not steady.
  FlowSeries growing;
  for (int k = 0; k < 400; ++k)
    growing.add(0.1 * k, 0.01 * k, 0.5);
  CHECK_FALSE(growing.is_steady());
  CHECK_FALSE(growing.velocity.steady);
}
