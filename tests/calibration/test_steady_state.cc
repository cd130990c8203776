// Steady-state detection and batch-means errors on synthetic series with
// known answers: AR(1) noise (exact variance of the mean), an exponential
// relaxation to a known plateau, and series that are still drifting.

#include "synthetic.h"

#include <granular/calibration/sample.h>
#include <granular/calibration/statistics.h>
#include <granular/calibration/steady_state.h>
#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace granular;
using namespace granular::calibration;
using namespace granular::calibration::testing;

namespace
{
  std::vector<double> times(std::size_t n, double dt)
  {
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k)
      t[k] = k * dt;
    return t;
  }
} // namespace

TEST_CASE("batch means give the variance of the mean of AR(1) noise", "[calibration][steady]")
{
  // ρ = 0.9: integrated autocorrelation time (1+ρ)/(1−ρ) = 19, so the naive
  // SE sd/sqrt(n) is sqrt(19) = 4.4 times too small. Over 200 seeds:
  //  - mean of SE²/Var_exact: each ratio ~ χ²_19/19 (sd 0.32), the mean of
  //    200 has sd 0.023; batch bias for batches ≥ 500 points is −2 %;
  //    we accept [0.9, 1.1];
  //  - the t interval mean ± t_{0.975,19} SE covers 0 at 95 %: accept 90-99 %.
  const double      rho = 0.9, s = 1.0;
  const std::size_t n   = 20000;
  const auto        t   = times(n, 1e-3);
  double            ratio = 0.0, naive_ratio = 0.0;
  int               covered = 0, steady = 0;
  const int         n_seeds = 200;
  for (int seed = 0; seed < n_seeds; ++seed)
    {
      std::mt19937_64   rng(seed);
      const auto        y  = ar1(n, rho, s, rng);
      const SteadyState st = detect_steady_state(t, y);
      steady += st.steady;
      const std::size_t m = n - st.start_index;
      ratio += st.standard_error * st.standard_error / ar1_variance_of_mean(m, rho, s) / n_seeds;
      covered += std::abs(st.mean) <= student_t_quantile(0.975, st.dof) * st.standard_error;
      double var = 0.0;
      for (std::size_t k = st.start_index; k < n; ++k)
        var += (y[k] - st.mean) * (y[k] - st.mean);
      naive_ratio += std::sqrt(var / (m - 1) / m) / st.standard_error / n_seeds;
    }
  std::cout << "AR(1) rho 0.9: mean SE^2/Var_exact " << ratio << ", coverage " << covered << "/" << n_seeds
            << ", steady " << steady << "/" << n_seeds << ", naive/batch SE " << naive_ratio << "\n";
  CHECK(ratio == Approx(1.0).margin(0.1));
  CHECK(covered >= 180);
  CHECK(covered <= 198);
  // A stationary series is steady unless the trend test (|t| > 3, dof 18,
  // false alarm 0.8 %) fires: expect ~198 of 200.
  CHECK(steady >= 190);
  CHECK(naive_ratio == Approx(1.0 / std::sqrt(19.0)).epsilon(0.2));
}

TEST_CASE("steady state of an exponential relaxation is found on the plateau", "[calibration][steady]")
{
  // y = 0.5 + A exp(−t/τ) + noise of standard deviation σ (white, and AR(1)
  // with ρ = 0.8). The transient falls below σ at t_σ = τ ln(A/σ) = 3.0 τ.
  // Stated tolerance, for every one of 100 seeds: the detected start lies in
  // [t_σ − τ, t_σ + 4τ], i.e. the transient left at the start is below e·σ
  // and no more than 4τ of plateau is thrown away (measured: 2.2-6.2 τ).
  // In ≥ 95 % of seeds the mean is within 3 SE of the plateau (the residual
  // transient does not bias it beyond its error) and the window is steady.
  const double A = 0.2, tau = 1.0, plateau = 0.5, sigma = 0.01, t_sigma = tau * std::log(A / sigma);
  const std::size_t n = 2000;
  const auto        t = times(n, 0.01);
  for (double rho : {0.0, 0.8})
    {
      int         ok_start = 0, ok_mean = 0, steady = 0;
      double      start_sum = 0.0, start_min = 1e300, start_max = 0.0;
      const int   n_seeds = 100;
      for (int seed = 0; seed < n_seeds; ++seed)
        {
          std::mt19937_64 rng(100 + seed);
          // AR(1) with stationary sd σ: innovations σ sqrt(1 − ρ²).
          auto y = ar1(n, rho, sigma * std::sqrt(1 - rho * rho), rng);
          for (std::size_t k = 0; k < n; ++k)
            y[k] += plateau + A * std::exp(-t[k] / tau);
          const SteadyState st = detect_steady_state(t, y);
          steady += st.steady;
          start_sum += st.start_time / n_seeds;
          start_min = std::min(start_min, st.start_time), start_max = std::max(start_max, st.start_time);
          ok_start += st.start_time >= t_sigma - tau && st.start_time <= t_sigma + 4.0 * tau;
          ok_mean += std::abs(st.mean - plateau) <= 3.0 * st.standard_error;
        }
      std::cout << "relaxation (rho " << rho << "): mean start " << start_sum << " (t_sigma " << t_sigma
                << "), range [" << start_min << ", " << start_max << "], start ok " << ok_start << ", mean ok " << ok_mean << ", steady " << steady << " of "
                << n_seeds << "\n";
      CHECK(ok_start == n_seeds);
      CHECK(ok_mean >= 95);
      CHECK(steady >= 95);
    }
}

TEST_CASE("a series that still relaxes or drifts is not steady", "[calibration][steady]")
{
  const std::size_t n = 2000;
  const auto        t = times(n, 0.01); // 20 s
  std::mt19937_64   rng(11);
  const auto        noise = ar1(n, 0.0, 0.01, rng);
  SECTION("relaxation time comparable with the run")
  {
    std::vector<double> y(n);
    for (std::size_t k = 0; k < n; ++k)
      y[k] = 0.5 + 0.2 * std::exp(-t[k] / 20.0) + noise[k];
    const SteadyState st = detect_steady_state(t, y);
    INFO(st.diagnostics);
    CHECK_FALSE(st.steady);
    CHECK(st.diagnostics.find("run longer") != std::string::npos);
  }
  SECTION("linear drift of 5 noise sigmas over the run")
  {
    std::vector<double> y(n);
    for (std::size_t k = 0; k < n; ++k)
      y[k] = 0.5 + 0.05 * t[k] / 20.0 + noise[k];
    CHECK_FALSE(detect_steady_state(t, y).steady);
  }
  SECTION("too short for the batches")
  {
    const std::vector<double> y(30, 1.0);
    CHECK_FALSE(detect_steady_state(times(30, 1.0), y).steady);
  }
  SECTION("a constant series is steady with zero error")
  {
    const std::vector<double> y(n, 2.5);
    const SteadyState         st = detect_steady_state(t, y);
    CHECK(st.steady);
    CHECK(st.mean == 2.5);
    CHECK(st.standard_error == 0.0);
  }
  SECTION("malformed input")
  {
    std::vector<double> y(n, 1.0), tt = t;
    y[7] = NAN;
    CHECK_THROWS_WITH(detect_steady_state(t, y), Catch::Matchers::Contains("index 7"));
    y[7]   = 1.0;
    tt[9] = tt[8];
    CHECK_THROWS_AS(detect_steady_state(tt, y), InputError);
    SteadyStateOptions bad;
    bad.n_batches = 2;
    CHECK_THROWS_AS(detect_steady_state(t, y, bad), InputError);
  }
}

TEST_CASE("a shear-cell run reduces to one sample on the common steady window", "[calibration][steady]")
{
  // τ and P fluctuate together (μ steadier than either), φ relaxes slowest.
  const std::size_t n = 4000;
  const auto        t = times(n, 1e-3);
  std::mt19937_64   rng(21);
  const auto        a = ar1(n, 0.7, 0.02, rng), b = ar1(n, 0.7, 0.003, rng), c = ar1(n, 0.5, 0.001, rng);
  ShearCellSeries   s;
  s.label = "synthetic run";
  const double P0 = 1000.0, mu0 = 0.45, phi0 = 0.58, rate = 50.0;
  for (std::size_t k = 0; k < n; ++k)
    {
      const double P = P0 * (1 + a[k]);
      s.time.push_back(t[k]);
      s.pressure.push_back(P);
      s.shear_stress.push_back((mu0 + b[k] + 0.1 * std::exp(-t[k] / 0.1)) * P);
      s.solid_fraction.push_back(phi0 + c[k] + 0.02 * std::exp(-t[k] / 0.3));
      s.shear_rate.push_back(rate);
    }
  const GrainProperties g{1e-3, 2500.0};
  const SeriesAnalysis  r = analyse_shear_cell_series(s, g);
  INFO(r.diagnostics);
  REQUIRE(r.steady);
  // φ's transient 0.02 e^{−t/0.3} is below its noise 0.001·(1/sqrt(1−0.25)) after ~0.9 s.
  CHECK(r.sample.steady_start_time > 0.5);
  CHECK(std::abs(r.sample.friction.value - mu0) < 4 * r.sample.friction.standard_error);
  CHECK(std::abs(r.sample.solid_fraction.value - phi0) < 4 * r.sample.solid_fraction.standard_error);
  CHECK(std::abs(r.sample.pressure.value - P0) < 4 * r.sample.pressure.standard_error);
  // I from its own series: γ̇ d sqrt(ρ/P) averaged, close to the value at the mean P.
  CHECK(r.sample.inertial_number.value == Approx(rate * 1e-3 / std::sqrt(P0 / 2500.0)).epsilon(0.01));
  CHECK(r.sample.shear_rate.standard_error == 0.0);
  // μ's error is that of μ(t) = τ/P, far below what τ and P's errors would suggest.
  CHECK(r.sample.friction.standard_error < 0.5 * mu0 * r.sample.pressure.standard_error / P0);

  s.pressure[10] = -1.0;
  CHECK_THROWS_AS(analyse_shear_cell_series(s, g), InputError);
}

TEST_CASE("run_until_steady: checks from the minimum, every interval, up to the maximum",
          "[calibration][steady_state]")
{
  using granular::calibration::run_until_steady;
  std::vector<double> checked;
  double              x = 0;
  auto                advance = [&] { return x += 1.0; };
  // Never steady: checks at 3, 5, 7, 9, then the maximum (10) ends the run.
  CHECK(!run_until_steady(advance, [&] { checked.push_back(x); return false; }, {3, 2, 10}));
  CHECK(checked == std::vector<double>{3, 5, 7, 9});
  CHECK(x == 10);
  // Steady at the third check.
  checked.clear();
  x = 0;
  CHECK(run_until_steady(advance, [&] { checked.push_back(x); return checked.size() == 3; }, {3, 2, 10}));
  CHECK(x == 7);
  // A check that falls on the maximum is made before the run gives up.
  checked.clear();
  x = 0;
  CHECK(run_until_steady(advance, [&] { checked.push_back(x); return x == 4; }, {2, 2, 4}));
  CHECK(checked == std::vector<double>{2, 4});
}
