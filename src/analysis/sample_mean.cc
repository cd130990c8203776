#include <granular/analysis/sample_mean.h>

namespace granular::analysis
{
  double mean(const std::vector<double> &x)
  {
    double m = 0;
    for (const double v : x)
      m += v / double(x.size());
    return m;
  }
} // namespace granular::analysis
