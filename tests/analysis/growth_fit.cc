// fit_exponential_growth: exact hinges, noisy plateau + exponential against
// the scatter the noise implies, and series that must not count as growth.
#include <granular/analysis/growth_fit.h>
#include <granular/core/errors.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace granular::analysis;

namespace
{
  constexpr double no_limit = std::numeric_limits<double>::infinity();

  std::vector<double> times(double t0, double dt, std::size_t n)
  {
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i)
      t[i] = t0 + dt * static_cast<double>(i);
    return t;
  }

  // A = A_p exp(n max(0, t − t_on)) exp(σ ε), ε standard normal.
  std::vector<double> hinge(const std::vector<double> &t, double A_p, double n, double t_on,
                            double sigma = 0, std::mt19937_64 *rng = nullptr)
  {
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double>              A;
    for (double ti : t)
      A.push_back(A_p * std::exp(n * std::max(0.0, ti - t_on) + (rng ? sigma * noise(*rng) : 0)));
    return A;
  }
} // namespace

TEST_CASE("a pure exponential gives the onset at the first time and the exact rate")
{
  const std::vector<double> t = times(0.1, 0.03, 31);
  const GrowthFit           f = fit_exponential_growth(t, hinge(t, 2e-3, 3.0, -1.0), no_limit);
  REQUIRE(f.valid);
  CHECK(f.growth_rate == Approx(3.0).epsilon(1e-12));
  CHECK(f.onset_time == Approx(0.1).epsilon(1e-14));
  CHECK(f.plateau_points == 0);
  CHECK(f.points == 31);
  CHECK(f.plateau == Approx(2e-3 * std::exp(3.0 * 1.1)).epsilon(1e-12)); // the fitted A at t = 0.1
  CHECK(f.log_amplitude0 == Approx(std::log(2e-3) + 3.0).epsilon(1e-12));
  CHECK(f.growth_rate_error < 1e-10);
  CHECK(f.r_squared == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("an exact hinge between two samples gives its onset and rate and plateau")
{
  // Onset 0.613 s falls between the samples at 0.60 and 0.62 s: found by the
  // meeting of the plateau and line fits, not rounded to a sample.
  const std::vector<double> t = times(0.0, 0.02, 101);
  const std::vector<double> A = hinge(t, 1e-3, 4.0, 0.613);
  const GrowthFit           f = fit_exponential_growth(t, A, 0.1);
  REQUIRE(f.valid);
  CHECK(f.growth_rate == Approx(4.0).epsilon(1e-10));
  CHECK(f.onset_time == Approx(0.613).epsilon(1e-10));
  CHECK(f.plateau == Approx(1e-3).epsilon(1e-10));
  CHECK(f.log_amplitude0 == Approx(std::log(1e-3) - 4.0 * 0.613).epsilon(1e-10));
  CHECK(f.plateau_points == 31);                       // 0 .. 0.60 s
  CHECK(f.t_begin == Approx(0.62));
  CHECK(f.t_end == Approx(1.76));                      // A(1.78) = 0.1065 ≥ the limit 0.1
  CHECK(f.points == 58);
  // Zeros (a mode that is not resolved yet) are skipped, not fitted.
  std::vector<double> with_gaps = A;
  with_gaps[3] = with_gaps[40] = 0.0;
  const GrowthFit g = fit_exponential_growth(t, with_gaps, 0.1);
  CHECK(g.growth_rate == Approx(4.0).epsilon(1e-10));
  CHECK(g.onset_time == Approx(0.613).epsilon(1e-10));
}

TEST_CASE("plateau + exponential with 5% noise: n and onset within 4 standard errors over 20 seeds")
{
  // ln A carries N(0, σ²) noise, σ = 0.05. The standard errors it implies
  // for the three-parameter hinge (ln A_p, n, t_on) are σ sqrt(diag (JᵀJ)⁻¹),
  // J = [1, x, −n [x > 0]], x = max(0, t − t_on), over the true samples.
  // The onset's has a closed form to check against: σ/n · sqrt(1/N_p +
  // 4/N_e), the plateau mean and the line's value at its start
  // (σ²(1/N_e + 3/N_e) for uniform samples), shifted along the slope n.
  const double              sigma = 0.05, n = 4.0, t_on = 0.613, limit = 0.1;
  const std::vector<double> t     = times(0.0, 0.02, 101);
  std::vector<double>       x;
  for (double ti : t)
    if (1e-3 * std::exp(n * std::max(0.0, ti - t_on)) < limit)
      x.push_back(std::max(0.0, ti - t_on));
  Eigen::MatrixXd J(x.size(), 3);
  for (std::size_t i = 0; i < x.size(); ++i)
    J.row(static_cast<long>(i)) << 1.0, x[i], x[i] > 0 ? -n : 0.0;
  const Eigen::Matrix3d C    = (J.transpose() * J).inverse();
  const double          se_n = sigma * std::sqrt(C(1, 1)), se_t = sigma * std::sqrt(C(2, 2));
  const double          n_p = 31, n_e = static_cast<double>(x.size()) - n_p;
  CHECK(se_t == Approx(sigma / n * std::sqrt(1 / n_p + 4 / n_e)).epsilon(0.05));
  CHECK(se_n == Approx(0.0196).epsilon(0.01));

  std::mt19937_64 rng(20240611);
  double          sum_sq_n = 0, sum_sq_t = 0, reported_n = 0, reported_t = 0;
  for (int seed = 0; seed < 20; ++seed)
    {
      const GrowthFit f = fit_exponential_growth(t, hinge(t, 1e-3, n, t_on, sigma, &rng), limit);
      REQUIRE(f.valid);
      CHECK(std::abs(f.growth_rate - n) <= 4 * se_n);
      CHECK(std::abs(f.onset_time - t_on) <= 4 * se_t);
      CHECK(std::abs(std::log(f.plateau / 1e-3)) <= 4 * sigma / std::sqrt(n_p));
      sum_sq_n += (f.growth_rate - n) * (f.growth_rate - n);
      sum_sq_t += (f.onset_time - t_on) * (f.onset_time - t_on);
      reported_n += f.growth_rate_error / 20;
      reported_t += f.onset_time_error / 20;
    }
  // The fit's own error estimates match the implied ones and the scatter
  // over the seeds (an rms of 20 samples: within a factor 1.6 either way).
  CHECK(reported_n == Approx(se_n).epsilon(0.2));
  CHECK(reported_t == Approx(se_t).epsilon(0.2));
  const double rms_n = std::sqrt(sum_sq_n / 20), rms_t = std::sqrt(sum_sq_t / 20);
  CHECK(rms_n / reported_n > 1 / 1.6);
  CHECK(rms_n / reported_n < 1.6);
  CHECK(rms_t / reported_t > 1 / 1.6);
  CHECK(rms_t / reported_t < 1.6);
}

TEST_CASE("series that never leave the plateau are not valid growth")
{
  const std::vector<double> t = times(0.0, 0.02, 100);
  // Exactly flat.
  CHECK_FALSE(fit_exponential_growth(t, std::vector<double>(100, 1e-3), no_limit).valid);
  // Flat with 5% log-normal noise, and pure noise of a mode that carries no
  // signal (Rayleigh amplitudes: |complex Gaussian|, ln A scatter 0.64):
  // not one of 200 seeds each passes for growth.
  std::mt19937_64                  rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int                              accepted = 0;
  for (int seed = 0; seed < 200; ++seed)
    {
      std::vector<double> rayleigh(t.size());
      for (double &a : rayleigh)
        a = 1e-4 * std::hypot(gauss(rng), gauss(rng));
      accepted += fit_exponential_growth(t, hinge(t, 1e-3, 0.0, 0.0, 0.05, &rng), no_limit).valid;
      accepted += fit_exponential_growth(t, rayleigh, no_limit).valid;
    }
  CHECK(accepted == 0);
  // Decay is not growth.
  CHECK_FALSE(fit_exponential_growth(t, hinge(t, 1e-3, -2.0, 0.5), no_limit).valid);
  // Growth that reaches the limit after 2 samples leaves too few to fit.
  const GrowthFit f = fit_exponential_growth(t, hinge(t, 1e-3, 50.0, 0.0), 1.1e-3 * std::exp(1.0));
  CHECK_FALSE(f.valid);
  CHECK(f.points == 0);
}

TEST_CASE("fit_exponential_growth rejects unusable input")
{
  using granular::InputError;
  CHECK_THROWS_AS(fit_exponential_growth({0, 1, 2}, {1, 2}, 1.0), InputError);
  CHECK_THROWS_AS(fit_exponential_growth({0, 2, 1}, {1, 2, 3}, 10.0), InputError);
  CHECK_THROWS_AS(fit_exponential_growth({0, 1, NAN}, {1, 2, 3}, 10.0), InputError);
  CHECK_THROWS_AS(fit_exponential_growth({0, 1, 2}, {1, NAN, 3}, 10.0), InputError);
  CHECK_THROWS_AS(fit_exponential_growth({0, 1, 2}, {1, 2, 3}, 0.0), InputError);
}
