#include <granular/analysis/argument_check.h>
#include <granular/analysis/convergence.h>

#include <cmath>
#include <string>

namespace granular::analysis
{
  std::vector<double> observed_orders(const std::vector<double> &h, const std::vector<double> &e)
  {
    if (h.size() != e.size())
      reject_input("observed_orders", std::to_string(h.size()) + " resolutions and " + std::to_string(e.size()) +
                                        " errors");
    std::vector<double> p(h.size(), 0.0);
    for (std::size_t k = 1; k < h.size(); ++k)
      if (e[k - 1] > 0 && e[k] > 0 && h[k - 1] > 0 && h[k] > 0 && h[k - 1] != h[k])
        p[k] = std::log(e[k - 1] / e[k]) / std::log(h[k - 1] / h[k]);
    return p;
  }
} // namespace granular::analysis
