#ifndef granular_calibration_steady_state_h
#define granular_calibration_steady_state_h

/**
 * @file
 * Steady-state detection for one time series y(t) of a shear-cell run
 * (μ(t), P(t), φ(t)...), and its mean with a standard error that accounts
 * for autocorrelation. docs/theory/calibration.md §3 states the criterion:
 *
 *  1. Start of the steady window by MSER-m (White 1997; Hoad, Robinson &
 *     Davies 2010): average the series in batches of m points z_j and pick
 *     the truncation d that minimises  Σ_{j≥d} (z_j − z̄_d)² / (K − d)²,
 *     i.e. the squared standard error of the mean of what is kept; d is
 *     searched in the first `max_truncation_fraction` of the series only, so
 *     a quiet tail cannot be mistaken for the plateau.
 *  2. Mean and standard error by non-overlapping batch means over the kept
 *     window (B batches; SE = sd(batch means)/sqrt(B)).
 *  3. Acceptance: the least-squares slope of the batch means against time
 *     is consistent with zero, |slope| ≤ k · SE(slope). A run still
 *     relaxing fails this test and must run longer.
 */

#include <cstddef>
#include <string>
#include <functional>
#include <vector>

namespace granular::calibration
{
  struct SteadyStateOptions
  {
    std::size_t mser_batch_size         = 5;   ///< m of MSER-m (White 1997 uses 5)
    double      max_truncation_fraction = 0.5; ///< the start lies in the first half
    std::size_t n_batches               = 20;  ///< B, batches of the batch means
    double      trend_tolerance         = 3.0; ///< k of |slope| ≤ k SE(slope)

    /// Throws InputError for m = 0, B < 4, fraction outside (0, 1), k ≤ 0.
    void validate() const;
  };

  /// Non-overlapping batch means of y[begin, end).
  struct BatchMeans
  {
    double      mean           = 0.0;
    double      standard_error = 0.0; ///< sd of the batch means / sqrt(B)
    std::size_t n_batches      = 0;
    std::size_t batch_size     = 0;   ///< points per batch
    std::size_t first_index    = 0;   ///< first point used (the remainder is dropped at the start)
    /// Lag-1 correlation of the batch means: near 0 when the batches are
    /// long compared with the correlation time (the SE is then reliable).
    double      lag1_correlation = 0.0;
    std::vector<double> batch_values;  ///< the batch means, in time order
  };

  /**
   * Batch means of y[begin, end) with `n_batches` batches of
   * floor((end − begin)/n_batches) points; the remainder is dropped at the
   * start (closest to the transient). InputError if a batch would be empty.
   */
  BatchMeans batch_means(const std::vector<double> &y, std::size_t begin, std::size_t end,
                         std::size_t n_batches);

  struct SteadyState
  {
    bool        steady      = false;
    std::size_t start_index = 0;   ///< first point of the steady window
    double      start_time  = 0.0;
    double      mean           = 0.0;
    double      standard_error = 0.0; ///< batch-means SE (autocorrelation included)
    /// dof of the standard error (B − 1): for t-based intervals.
    double      dof         = 0.0;
    std::size_t n_batches   = 0;
    std::size_t batch_size  = 0;
    /// Change over the window implied by the fitted slope of the batch means
    /// (slope · window duration), and its standard error.
    double      drift                = 0.0;
    double      drift_standard_error = 0.0;
    double      batch_lag1_correlation = 0.0;
    /// One line saying why the window was accepted or refused.
    std::string diagnostics;
  };

  /**
   * Steady state of y(t) (criterion above). t must be strictly increasing
   * and as long as y, all values finite (InputError otherwise, naming the
   * index). A series too short for the batches (fewer than
   * 2 · n_batches points in the admissible window) is reported as not
   * steady, so a caller can keep running and ask again.
   */
  SteadyState detect_steady_state(const std::vector<double> &t, const std::vector<double> &y,
                                  const SteadyStateOptions &options = {});

  /**
   * Mean, SE and trend of y over the window [start, end) with the batch
   * means and the trend test of detect_steady_state(): used to evaluate
   * several series of one run over a common window.
   */
  SteadyState steady_window(const std::vector<double> &t, const std::vector<double> &y,
                            std::size_t start, const SteadyStateOptions &options = {});

  /// When a run that grows its series asks whether it is steady: from
  /// `minimum` on, then every `check_interval`, until `maximum` (all in the
  /// run's own measure of progress: a time, a strain).
  struct SteadyRunSchedule
  {
    double minimum        = 0.0;
    double check_interval = 1.0;
    double maximum        = 1.0;
  };

  /**
   * The run-to-steady-state loop of the DEM scenes: calls advance() (one
   * output interval: run, record the series; returns the progress reached)
   * and, whenever the progress has passed the next check (the first at
   * `minimum`), is_steady(); true as soon as that says steady. False once
   * the progress reaches `maximum` without (checked after the test, so a
   * run steady at its last check is steady): the caller reports the time
   * limit with its diagnostics.
   */
  bool run_until_steady(const std::function<double()> &advance, const std::function<bool()> &is_steady,
                        const SteadyRunSchedule &schedule);
} // namespace granular::calibration

#endif
