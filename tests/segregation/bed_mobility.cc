// The vibrated bed's time-series reductions (segregation/bed_mobility.h) on
// series whose answers are known.
#include <granular/analysis/series_statistics.h>
#include <granular/segregation/bed_mobility.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::segregation;

TEST_CASE("Horizontal diffusion: a quarter of the MSD's slope over the second half only")
{
  std::vector<double> t, msd;
  for (int k = 0; k < 40; ++k)
    {
      t.push_back(0.05 * k);
      // A cage plateau over the first half, then 4 D t with D = 0.03 (a
      // fit over the whole series would give less).
      msd.push_back(k < 20 ? 0.01 * std::sqrt(double(k)) : 0.2 + 4 * 0.03 * (t.back() - 1.0));
    }
  CHECK(horizontal_diffusion(t, msd) == Approx(0.03).epsilon(1e-12));
}

TEST_CASE("Batch drift, last-period mean, mean of a series")
{
  std::vector<double> y;
  for (int k = 0; k < 100; ++k)
    y.push_back(2.0 + 0.5 * k);
  // 10 batches of 10: first mean 4.25, last 49.25.
  CHECK(batch_drift(y, 10) == Approx(45.0).epsilon(1e-13));
  CHECK(mean_of_last(y, 4) == Approx(2.0 + 0.5 * 97.5).epsilon(1e-14));
  CHECK(granular::analysis::mean(y) == Approx(2.0 + 0.5 * 49.5).epsilon(1e-14));
}

TEST_CASE("The bed's mean height leaves the intruder out")
{
  granular::dem::ParticleSet p;
  for (int k = 0; k < 4; ++k)
    p.add(k + 1, 0, 1e-3, 1e-6, granular::dem::Vector3(0, 0, 1.0 + k));
  CHECK(mean_height_without(p, p.size()) == Approx(2.5).epsilon(1e-15));
  CHECK(mean_height_without(p, 3) == Approx(2.0).epsilon(1e-15)); // the top one left out
  CHECK(mean_height_without(p, 0) == Approx(3.0).epsilon(1e-15));
}
