#ifndef granular_analysis_sample_mean_h
#define granular_analysis_sample_mean_h

/**
 * @file
 * The arithmetic mean of a series, the one reduction that the DEM scenes
 * and the segregation measurements average their samples with.
 */

#include <vector>

namespace granular::analysis
{
  /// (1/n) Σ x_i, summed as x_i/n (the order the figures were made with);
  /// 0 for an empty series.
  double mean(const std::vector<double> &x);
} // namespace granular::analysis

#endif
