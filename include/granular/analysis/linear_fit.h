#ifndef granular_analysis_linear_fit_h
#define granular_analysis_linear_fit_h

/**
 * @file
 * Ordinary least-squares straight line y = intercept + slope x, with the
 * standard error of the slope. The growth fits of this module are all
 * straight lines in suitable coordinates (ln A against the time since
 * onset), so they share this one.
 */

#include <cstddef>
#include <vector>

namespace granular::analysis
{
  struct LineFit
  {
    double      slope       = 0;
    double      intercept   = 0;
    double      slope_error = 0; ///< standard error of the slope, residual variance SSE/(n−2); 0 for n = 2
    double      r_squared   = 0; ///< 1 − SSE/Σ(y − ȳ)²; 1 if y is constant and fitted exactly
    std::size_t n           = 0; ///< number of points
    double      residual_sum_of_squares = 0; ///< SSE = Σ(y − intercept − slope x)²
  };

  /// Least-squares line through (x_i, y_i). Throws InputError for different
  /// sizes, fewer than 2 points, a non-finite value or all x equal.
  LineFit fit_line(const std::vector<double> &x, const std::vector<double> &y);
} // namespace granular::analysis

#endif
