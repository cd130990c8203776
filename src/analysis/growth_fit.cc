// The hinge fit of ln A(t): plateau, then exponential growth, meeting at the
// onset time. For a fixed onset t_on the model ln A = b + n max(0, t − t_on)
// is a straight line in the abscissa max(0, t − t_on), so every candidate
// onset is one fit_line(); the onset is the candidate of least residual.
#include <granular/analysis/argument_check.h>
#include <granular/analysis/growth_fit.h>
#include <granular/analysis/linear_fit.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace granular::analysis
{
  namespace
  {
    constexpr const char *where = "fit_exponential_growth";

    struct Series
    {
      std::vector<double> t, y; // y = ln A
    };

    // The fitted prefix: samples before the first A ≥ limit, A > 0 only.
    Series fitted_prefix(const std::vector<double> &t, const std::vector<double> &A, double limit)
    {
      if (t.size() != A.size())
        reject_input(where, std::to_string(t.size()) + " times and " + std::to_string(A.size()) +
                              " amplitudes");
      if (!(limit > 0))
        reject_argument(where, "amplitude limit", limit, "(0, inf]");
      for (std::size_t i = 0; i < t.size(); ++i)
        {
          if (!std::isfinite(t[i]))
            reject_argument(where, "time " + std::to_string(i), t[i], "(-inf, inf) s");
          if (i > 0 && !(t[i] > t[i - 1]))
            reject_argument(where, "time " + std::to_string(i), t[i],
                            ("(" + std::to_string(t[i - 1]) + ", inf) s (increasing)").c_str());
          if (std::isnan(A[i]))
            reject_argument(where, "amplitude " + std::to_string(i), A[i], "[-inf, inf]");
        }
      Series s;
      for (std::size_t i = 0; i < t.size() && A[i] < limit; ++i)
        if (A[i] > 0)
          {
            s.t.push_back(t[i]);
            s.y.push_back(std::log(A[i]));
          }
      return s;
    }

    std::vector<double> time_since(const Series &s, double t_on)
    {
      std::vector<double> x(s.t.size());
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = std::max(0.0, s.t[i] - t_on);
      return x;
    }

    struct Hinge
    {
      double      t_on      = 0;
      std::size_t first_exp = 0; // index of the first sample with t ≥ t_on
      double      sse       = std::numeric_limits<double>::infinity();
    };

    // Hinge between samples h and h+1: the plateau fit of samples 0..h and the
    // line fit of h+1..N−1, if they meet strictly inside (t_h, t_{h+1}) (then
    // the continuity constraint is inactive and this is the constrained
    // optimum on that interval; otherwise the optimum is at a sample hinge).
    Hinge interior_hinge(const Series &s, std::size_t h)
    {
      double c = 0;
      for (std::size_t i = 0; i <= h; ++i)
        c += s.y[i];
      c /= static_cast<double>(h + 1);
      double sse = 0;
      for (std::size_t i = 0; i <= h; ++i)
        sse += (s.y[i] - c) * (s.y[i] - c);
      const std::vector<double> t(s.t.begin() + static_cast<long>(h) + 1, s.t.end());
      const std::vector<double> y(s.y.begin() + static_cast<long>(h) + 1, s.y.end());
      const LineFit line = fit_line(t, y);
      Hinge         result;
      if (line.slope == 0)
        return result;
      const double t_meet = (c - line.intercept) / line.slope;
      if (t_meet > s.t[h] && t_meet < s.t[h + 1])
        result = {t_meet, h + 1, sse + line.residual_sum_of_squares};
      return result;
    }

    struct Errors
    {
      double n = 0, t_on = 0;
    };

    // Linearised standard errors of (ln A_p, n, t_on): covariance
    // s² (JᵀJ)⁻¹ with the model's derivatives 1, max(0, t − t_on) and
    // −n [t > t_on], s² = SSE/(N − 3). Falls back to the line's error of n
    // (t_on not free) without plateau samples or with too few samples.
    Errors hinge_errors(const Series &s, double t_on, std::size_t plateau_points, const LineFit &line)
    {
      const std::size_t N = s.t.size();
      if (plateau_points == 0 || N <= 3)
        return {line.slope_error, 0.0};
      Eigen::MatrixXd J(N, 3);
      for (std::size_t i = 0; i < N; ++i)
        {
          const double x = std::max(0.0, s.t[i] - t_on);
          J(i, 0)        = 1.0;
          J(i, 1)        = x;
          J(i, 2)        = x > 0 ? -line.slope : 0.0;
        }
      const Eigen::Matrix3d JtJ = J.transpose() * J;
      Eigen::FullPivLU<Eigen::Matrix3d> lu(JtJ);
      if (!lu.isInvertible()) // n = 0: the onset is undetermined
        return {line.slope_error, 0.0};
      const Eigen::Matrix3d C  = lu.inverse();
      const double          s2 = line.residual_sum_of_squares / static_cast<double>(N - 3);
      return {std::sqrt(s2 * C(1, 1)), std::sqrt(s2 * C(2, 2))};
    }

    // The least-residual hinge. A later candidate wins only by more than
    // round-off (1e-13 of Σ(y − ȳ)²): on exact data the plain log-linear fit
    // must not lose to a plateau of one sample that meets the line at
    // t_0 + 1e-16.
    Hinge best_hinge(const Series &s, std::size_t min_points)
    {
      const std::size_t N = s.t.size();
      double            y_mean = 0, syy = 0;
      for (double y : s.y)
        y_mean += y / static_cast<double>(N);
      for (double y : s.y)
        syy += (y - y_mean) * (y - y_mean);
      const double tie  = 1e-13 * syy;
      Hinge        best;
      auto         take = [&](const Hinge &candidate) {
        if (candidate.sse < best.sse - tie)
          best = candidate;
      };
      for (std::size_t h = 0; h + min_points <= N; ++h)
        {
          take({s.t[h], h, fit_line(time_since(s, s.t[h]), s.y).residual_sum_of_squares});
          if (h + 1 + min_points <= N)
            take(interior_hinge(s, h));
        }
      return best;
    }
  } // namespace

  GrowthFit fit_exponential_growth(const std::vector<double> &t, const std::vector<double> &A,
                                   double amplitude_limit, const GrowthFitOptions &options)
  {
    const Series      s          = fitted_prefix(t, A, amplitude_limit);
    const std::size_t min_points = std::max<std::size_t>(options.min_points, 2);
    GrowthFit         fit;
    if (s.t.size() < min_points)
      return fit;

    const Hinge   hinge = best_hinge(s, min_points);
    const LineFit line  = fit_line(time_since(s, hinge.t_on), s.y);
    const Errors  errors = hinge_errors(s, hinge.t_on, hinge.first_exp, line);
    fit.growth_rate       = line.slope;
    fit.growth_rate_error = errors.n;
    fit.onset_time_error  = errors.t_on;
    fit.r_squared         = line.r_squared;
    fit.onset_time        = hinge.t_on;
    fit.plateau           = std::exp(line.intercept);
    fit.log_amplitude0    = line.intercept - line.slope * hinge.t_on;
    fit.t_begin           = s.t[hinge.first_exp];
    fit.t_end             = s.t.back();
    fit.points            = s.t.size() - hinge.first_exp;
    fit.plateau_points    = hinge.first_exp;

    const double log_growth = fit.growth_rate * (fit.t_end - fit.onset_time);
    fit.valid = fit.growth_rate > 0 && log_growth >= options.min_log_growth &&
                fit.growth_rate >= options.min_significance * fit.growth_rate_error;
    return fit;
  }
} // namespace granular::analysis
