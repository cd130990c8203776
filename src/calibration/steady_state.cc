#include <granular/analysis/linear_fit.h>
#include <granular/calibration/steady_state.h>
#include <granular/core/errors.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace granular::calibration
{
  void SteadyStateOptions::validate() const
  {
    if (mser_batch_size == 0)
      throw InputError("steady state: MSER batch size must be >= 1");
    if (n_batches < 4)
      throw InputError("steady state: number of batches must be >= 4 (got " + std::to_string(n_batches) +
                       "): the trend test needs residual degrees of freedom");
    if (!(max_truncation_fraction > 0.0 && max_truncation_fraction < 1.0))
      throw InputError("steady state: maximum truncation fraction must lie in (0, 1), got " +
                       std::to_string(max_truncation_fraction));
    if (!(trend_tolerance > 0.0))
      throw InputError("steady state: trend tolerance must be > 0, got " + std::to_string(trend_tolerance));
  }

  namespace
  {
    void check_series(const std::vector<double> &t, const std::vector<double> &y)
    {
      if (t.size() != y.size())
        throw InputError("steady state: " + std::to_string(t.size()) + " times for " +
                         std::to_string(y.size()) + " values");
      for (std::size_t i = 0; i < y.size(); ++i)
        {
          if (!std::isfinite(y[i]) || !std::isfinite(t[i]))
            throw InputError("steady state: non-finite value or time at index " + std::to_string(i));
          if (i > 0 && !(t[i] > t[i - 1]))
            throw InputError("steady state: times must increase strictly (index " + std::to_string(i) + ")");
        }
    }

    /// Start index by MSER-m over truncations d·m ≤ fraction · n.
    std::size_t mser_start(const std::vector<double> &y, const SteadyStateOptions &o)
    {
      const std::size_t m = o.mser_batch_size, K = y.size() / m;
      // Offset by the last value so the suffix sums of squares do not cancel
      // catastrophically when |mean| ≫ fluctuations (P ~ 1e3 Pa ± 1 Pa).
      const double        offset = y.back();
      std::vector<double> z(K);
      for (std::size_t j = 0; j < K; ++j)
        {
          double s = 0.0;
          for (std::size_t i = 0; i < m; ++i)
            s += y[j * m + i] - offset;
          z[j] = s / m;
        }
      std::vector<double> s1(K + 1, 0.0), s2(K + 1, 0.0); // suffix sums
      for (std::size_t j = K; j-- > 0;)
        s1[j] = s1[j + 1] + z[j], s2[j] = s2[j + 1] + z[j] * z[j];
      const auto  d_max = static_cast<std::size_t>(o.max_truncation_fraction * K);
      std::size_t best  = 0;
      double      best_value = std::numeric_limits<double>::infinity();
      for (std::size_t d = 0; d <= d_max && d + 2 <= K; ++d)
        {
          const double n = static_cast<double>(K - d);
          const double ss = std::max(0.0, s2[d] - s1[d] * s1[d] / n);
          const double v  = ss / (n * n);
          if (v < best_value)
            best_value = v, best = d;
        }
      return best * m;
    }
  } // namespace

  BatchMeans batch_means(const std::vector<double> &y, std::size_t begin, std::size_t end, std::size_t n_batches)
  {
    if (end > y.size() || begin >= end || n_batches == 0 || (end - begin) / n_batches == 0)
      throw InputError("batch means: window [" + std::to_string(begin) + ", " + std::to_string(end) +
                       ") of a series of " + std::to_string(y.size()) + " points cannot hold " +
                       std::to_string(n_batches) + " batches");
    BatchMeans b;
    b.n_batches   = n_batches;
    b.batch_size  = (end - begin) / n_batches;
    b.first_index = end - b.n_batches * b.batch_size;
    b.batch_values.resize(n_batches);
    for (std::size_t k = 0; k < n_batches; ++k)
      {
        double s = 0.0;
        for (std::size_t i = 0; i < b.batch_size; ++i)
          s += y[b.first_index + k * b.batch_size + i];
        b.batch_values[k] = s / b.batch_size;
      }
    double mean = 0.0;
    for (double v : b.batch_values)
      mean += v;
    mean /= n_batches;
    double var = 0.0, lag = 0.0;
    for (std::size_t k = 0; k < n_batches; ++k)
      {
        var += (b.batch_values[k] - mean) * (b.batch_values[k] - mean);
        if (k > 0)
          lag += (b.batch_values[k] - mean) * (b.batch_values[k - 1] - mean);
      }
    b.mean             = mean;
    b.standard_error   = n_batches > 1 ? std::sqrt(var / (n_batches - 1) / n_batches) : 0.0;
    b.lag1_correlation = var > 0.0 ? lag / var : 0.0;
    return b;
  }

  SteadyState steady_window(const std::vector<double> &t, const std::vector<double> &y, std::size_t start,
                            const SteadyStateOptions &o)
  {
    o.validate();
    check_series(t, y);
    SteadyState s;
    s.start_index = start;
    if (start >= y.size() || y.size() - start < 2 * o.n_batches)
      {
        s.diagnostics = "not steady: window of " + std::to_string(y.size() - std::min(start, y.size())) +
                        " points is shorter than 2 x " + std::to_string(o.n_batches) + " batches; run longer";
        return s;
      }
    const BatchMeans b = batch_means(y, start, y.size(), o.n_batches);
    s.start_index            = b.first_index;
    s.start_time             = t[b.first_index];
    s.mean                   = b.mean;
    s.standard_error         = b.standard_error;
    s.dof                    = static_cast<double>(b.n_batches - 1);
    s.n_batches              = b.n_batches;
    s.batch_size             = b.batch_size;
    s.batch_lag1_correlation = b.lag1_correlation;

    // Trend of the batch means against the batch centre times; its SE from
    // their scatter about the line, which is valid because batch means of
    // long batches are nearly independent (lag-1 correlation reported).
    std::vector<double> tc(b.n_batches);
    for (std::size_t k = 0; k < b.n_batches; ++k)
      {
        const std::size_t i0 = b.first_index + k * b.batch_size, i1 = i0 + b.batch_size - 1;
        tc[k] = 0.5 * (t[i0] + t[i1]);
      }
    const analysis::LineFit trend    = analysis::fit_line(tc, b.batch_values);
    const double            slope    = trend.slope;
    const double            slope_se = trend.slope_error;
    const double duration = t.back() - t[b.first_index];
    s.drift                = slope * duration;
    s.drift_standard_error = slope_se * duration;
    // A noiseless constant series has slope = SE = 0: steady.
    s.steady = std::abs(slope) <= o.trend_tolerance * slope_se || (slope == 0.0 && slope_se == 0.0);

    std::ostringstream d;
    d.precision(4);
    d << (s.steady ? "steady" : "not steady") << ": window from t = " << s.start_time << " (index "
      << s.start_index << " of " << y.size() << "), drift over window " << s.drift << " +- "
      << s.drift_standard_error << " (tolerance " << o.trend_tolerance << " SE), mean " << s.mean << " +- "
      << s.standard_error << " from " << s.n_batches << " batches of " << s.batch_size
      << " points, batch lag-1 correlation " << s.batch_lag1_correlation;
    if (!s.steady)
      d << "; run longer";
    s.diagnostics = d.str();
    return s;
  }

  SteadyState detect_steady_state(const std::vector<double> &t, const std::vector<double> &y,
                                  const SteadyStateOptions &o)
  {
    o.validate();
    check_series(t, y);
    if (y.size() < 2 * o.n_batches || y.size() / o.mser_batch_size < 2)
      return steady_window(t, y, 0, o); // reports "too short"
    std::size_t start = mser_start(y, o);
    // MSER may cut so late that too few points remain for the batches; keep
    // the longest window that still fits them.
    if (y.size() - start < 2 * o.n_batches)
      start = y.size() - 2 * o.n_batches;
    // MSER weighs the residual transient against the variance only; the
    // trend test is sharper. If it rejects, advance the start one batch at a
    // time within the admissible part: a window that is still drifting
    // keeps failing (its later part drifts too), one that MSER cut a little
    // early passes after the next batch.
    const std::size_t mser  = start;
    const auto        limit = static_cast<std::size_t>(o.max_truncation_fraction * y.size());
    SteadyState       s     = steady_window(t, y, start, o);
    while (!s.steady && s.batch_size > 0 && start + s.batch_size <= limit &&
           y.size() - start - s.batch_size >= 2 * o.n_batches)
      {
        start += s.batch_size;
        s = steady_window(t, y, start, o);
      }
    if (start != mser)
      s.diagnostics += " (start advanced from the MSER truncation at index " + std::to_string(mser) + ")";
    return s;
  }

  bool run_until_steady(const std::function<double()> &advance, const std::function<bool()> &is_steady,
                        const SteadyRunSchedule &schedule)
  {
    double next_check = schedule.minimum;
    for (;;)
      {
        const double x = advance();
        if (x >= next_check)
          {
            next_check += schedule.check_interval;
            if (is_steady())
              return true;
          }
        if (x >= schedule.maximum)
          return false;
      }
  }
} // namespace granular::calibration
