#ifndef granular_analysis_series_statistics_h
#define granular_analysis_series_statistics_h

/**
 * @file
 * Reductions of a series of samples that the scenes report: the mean the
 * DEM scenes and the segregation measurements average with, and the
 * errors the verification scenes report: the largest relative deviation
 * from an exact value (plane shear), the difference of two sampled
 * profiles (chute start-up against its reference, a refinement study's
 * neighbouring runs).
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

  /// The difference e = a − b of two profiles sampled at the same points.
  struct ProfileDifference
  {
    double rms = 0; ///< sqrt((1/length) ∫ e² dz), trapezoidal rule on the uniform spacing dz
    double max = 0; ///< max_i |e_i|
  };

  /// InputError unless a and b have the same size.
  ProfileDifference profile_difference(const std::vector<double> &a, const std::vector<double> &b, double dz,
                                       double length);
} // namespace granular::analysis

#endif
