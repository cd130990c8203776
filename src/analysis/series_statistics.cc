#include <granular/analysis/series_statistics.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace granular::analysis
{
  double mean(const std::vector<double> &x)
  {
    double m = 0;
    for (const double v : x)
      m += v / double(x.size());
    return m;
  }

  double max_relative_deviation(const std::vector<double> &x, const double exact, const double scale)
  {
    double d = 0;
    for (const double v : x)
      {
        const double e = std::abs(v - exact) / scale;
        if (std::isnan(e))
          return std::numeric_limits<double>::quiet_NaN();
        d = std::max(d, e);
      }
    return d;
  }
} // namespace granular::analysis
