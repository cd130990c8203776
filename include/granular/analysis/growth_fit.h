#ifndef granular_analysis_growth_fit_h
#define granular_analysis_growth_fit_h

/**
 * @file
 * Growth rate of one amplitude series A(t): a Rayleigh–Taylor mode sits on
 * a plateau (seeded noise, start-up of the bed) and then grows like
 * e^{nt} until it is no longer small against its wavelength. The fit is a
 * continuous hinge in ln A: flat up to the onset t_on, a straight line of
 * slope n after it, t_on chosen by least squares.
 */

#include <cstddef>
#include <vector>

namespace granular::analysis
{
  struct GrowthFit
  {
    bool        valid             = false;
    double      growth_rate       = 0; ///< n [1/s] of A = A0 e^{nt}
    double      log_amplitude0    = 0; ///< ln A0 (A0 in the unit of A) at t = 0
    double      onset_time        = 0; ///< [s] where the plateau meets the exponential (the first fitted time if no plateau)
    double      plateau           = 0; ///< fitted plateau amplitude (the fitted A at the first time if no plateau)
    double      t_begin = 0, t_end = 0; ///< [s] first and last sample of the exponential part
    double      growth_rate_error = 0; ///< [1/s] standard error of n (see fit_exponential_growth)
    double      onset_time_error  = 0; ///< [s] standard error of t_on; 0 without a plateau
    double      r_squared         = 0; ///< of the hinge model in ln A, over all fitted samples
    std::size_t points            = 0; ///< samples in the exponential part (t ≥ t_on)
    std::size_t plateau_points    = 0; ///< samples before the onset
  };

  /// When a fitted hinge counts as exponential growth (valid = true).
  struct GrowthFitOptions
  {
    /// Fewest samples at t ≥ t_on.
    std::size_t min_points = 3;
    /// Least growth of the fitted exponential over its window,
    /// n (t_end − t_on), in e-folds: ln 10 asks for a decade, which noise
    /// on a plateau does not fake (docs/theory/analysis.md).
    double min_log_growth = 2.302585092994046;
    /// Least n / (standard error of n).
    double min_significance = 3.0;
  };

  /**
   * Hinge fit of ln A against t over the prefix of the series where
   * A < amplitude_limit (thesis: 0.4 λ); samples with A ≤ 0 in it are
   * skipped. Model: ln A = ln A_p for t < t_on, ln A_p + n (t − t_on) after.
   * t_on is scanned over the samples and, between two samples, taken where
   * the separate plateau and line fits meet if they meet there, the least
   * residual winning; t_on at the first sample is a plain log-linear fit.
   * Only hinges that leave ≥ options.min_points samples at t ≥ t_on are
   * tried. valid is false when there are too few samples, or when the best
   * hinge has n ≤ 0, grows by less than options.min_log_growth e-folds, or
   * has n < options.min_significance standard errors; the fitted numbers
   * are still reported then (all zero if no hinge could be fitted).
   *
   * Standard errors: linearised least squares of the three-parameter model
   * (ln A_p, n, t_on), residual variance SSE/(N − 3). Holding t_on fixed
   * would understate the error of n by a factor ~1.5 (the onset and the
   * rate trade off). Without a plateau (t_on at the first sample, a
   * boundary of the scan) the onset is not a free parameter: the plain
   * line's error of n, SSE/(N − 2), and onset_time_error = 0.
   *
   * Throws InputError for t and A of different sizes, a non-finite or not
   * strictly increasing t, a NaN A, or amplitude_limit ≤ 0 or NaN.
   */
  GrowthFit fit_exponential_growth(const std::vector<double> &t, const std::vector<double> &A,
                                   double amplitude_limit, const GrowthFitOptions &options = {});
} // namespace granular::analysis

#endif
