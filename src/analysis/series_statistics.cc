#include <granular/analysis/series_statistics.h>
#include <granular/core/errors.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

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

  ProfileDifference profile_difference(const std::vector<double> &a, const std::vector<double> &b, const double dz,
                                       const double length)
  {
    if (a.size() != b.size())
      throw InputError("profile_difference: profiles of " + std::to_string(a.size()) + " and " +
                       std::to_string(b.size()) + " samples");
    ProfileDifference d;
    double            integral = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      {
        const double e = a[i] - b[i];
        const double w = (i == 0 || i + 1 == a.size()) ? 0.5 : 1.0;
        integral += w * e * e * dz;
        d.max = std::max(d.max, std::abs(e));
      }
    d.rms = std::sqrt(integral / length);
    return d;
  }
} // namespace granular::analysis
