// Ordinary least-squares line, in centred sums (the abscissae of the growth
// fits are times of order seconds with spreads of order a tenth of that,
// where raw sums Σx², (Σx)² would cancel).
#include <granular/analysis/argument_check.h>
#include <granular/analysis/linear_fit.h>

#include <cmath>
#include <string>

namespace granular::analysis
{
  LineFit fit_line(const std::vector<double> &x, const std::vector<double> &y)
  {
    constexpr const char *where = "fit_line";
    if (x.size() != y.size())
      reject_input(where, std::to_string(x.size()) + " x and " + std::to_string(y.size()) +
                            " y values");
    const std::size_t n = x.size();
    if (n < 2)
      reject_argument(where, "number of points", static_cast<double>(n), "[2, inf)");
    double x_mean = 0, y_mean = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
          reject_input(where, "point " + std::to_string(i) + " is not finite");
        x_mean += x[i];
        y_mean += y[i];
      }
    x_mean /= static_cast<double>(n);
    y_mean /= static_cast<double>(n);
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double dx = x[i] - x_mean, dy = y[i] - y_mean;
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
      }
    if (!(sxx > 0))
      reject_input(where, "all x are equal (" + std::to_string(x_mean) + "): no slope");

    LineFit f;
    f.n         = n;
    f.slope     = sxy / sxx;
    f.intercept = y_mean - f.slope * x_mean;
    double sse  = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double r = y[i] - f.intercept - f.slope * x[i];
        sse += r * r;
      }
    f.residual_sum_of_squares = sse;
    f.slope_error = n > 2 ? std::sqrt(sse / static_cast<double>(n - 2) / sxx) : 0.0;
    f.r_squared   = syy > 0 ? 1.0 - sse / syy : 1.0;
    return f;
  }
} // namespace granular::analysis
