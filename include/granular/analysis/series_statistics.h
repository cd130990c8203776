#ifndef granular_analysis_series_statistics_h
#define granular_analysis_series_statistics_h

/**
 * @file
 * Reductions of a series of samples that the scenes report: the mean the
 * DEM scenes and the segregation measurements average with, and the
 * largest relative deviation from an exact value that the verification
 * scenes (plane shear) report as their error.
 */

#include <vector>

namespace granular::analysis
{
  /// (1/n) Σ x_i, summed as x_i/n (the order the figures were made with);
  /// 0 for an empty series.
  double mean(const std::vector<double> &x);

  /// max_i |x_i − exact| / scale; 0 for an empty series, and NaN if any
  /// sample is NaN (so that a broken field is not reported as exact).
  double max_relative_deviation(const std::vector<double> &x, double exact, double scale);
} // namespace granular::analysis

#endif
