// core: the progress line's ETA comes from the recent rate (RecentRate),
// so that a resumed run and a run that slows down are not misjudged.
#include <granular/core/progress.h>

#include <catch2/catch.hpp>

using granular::RecentRate;

TEST_CASE("RecentRate: a steady run's ETA is the work left over its rate", "[core][progress]")
{
  RecentRate rate(30.0);
  CHECK(rate.eta_seconds(10.0) < 0); // no sample: unknown
  rate.add(0.0, 0.0);
  CHECK(rate.eta_seconds(10.0) < 0); // one sample: unknown
  for (int k = 1; k <= 100; ++k)
    rate.add(k, 0.05 * k); // 0.05 units per second
  // 5 units done, 5 left at 0.05/s.
  CHECK(rate.eta_seconds(10.0) == Approx(100.0).epsilon(1e-12));
}

TEST_CASE("RecentRate: a resumed run counts only the work done since it started", "[core][progress]")
{
  // A run resumed at 2.5 of 10 that then does 0.01 per second: the
  // average-from-zero estimate would be (7.5 / 2.51) * 1 s = 3 s.
  RecentRate rate(30.0);
  rate.add(0.0, 2.5);
  rate.add(1.0, 2.51);
  CHECK(rate.eta_seconds(10.0) == Approx(749.0).epsilon(1e-9));
}

TEST_CASE("RecentRate: a run that slows down is judged by its recent steps", "[core][progress]")
{
  // 0.1 units/s for 100 s, then 0.01 units/s for 100 s: 11 units in
  // 200 s. The average would give (100 − 11) · 200/11 = 1618 s; the window
  // (30 s, or a quarter of the run) sees only the slow part: 8900 s.
  RecentRate rate(30.0);
  double     done = 0;
  for (int k = 0; k <= 200; ++k)
    {
      rate.add(k, done);
      done += k < 100 ? 0.1 : 0.01;
    }
  const double left = 100.0 - (done - 0.01);
  CHECK(rate.eta_seconds(100.0) == Approx(left / 0.01).epsilon(1e-6));
  // No progress over the window: unknown, not infinite.
  RecentRate stalled(5.0);
  for (int k = 0; k <= 20; ++k)
    stalled.add(k, 1.0);
  CHECK(stalled.eta_seconds(2.0) < 0);
}

TEST_CASE("RecentRate: a loop that reports every step keeps a bounded window", "[core][progress]")
{
  // A million reports over 1000 s (a DEM loop reporting each step): the
  // window (250 s at the end) keeps about a hundred of them (the gap is a
  // hundredth of the window when each was taken, and the window grew:
  // 117 here), and the rate is still the run's.
  RecentRate rate(30.0);
  for (int k = 0; k <= 1000000; ++k)
    rate.add(1e-3 * k, 2e-3 * k);
  CHECK(rate.size() <= 150);
  CHECK(rate.eta_seconds(4000.0) == Approx(1000.0).epsilon(1e-6));
}
