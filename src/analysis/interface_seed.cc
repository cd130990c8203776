#include <granular/analysis/interface_seed.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace granular::analysis
{
  InterfaceModes random_interface_modes(const unsigned int n, const double rms, const bool flat,
                                        const bool random_phases, const unsigned long seed)
  {
    InterfaceModes                         modes;
    std::mt19937_64                        rng(seed);
    std::normal_distribution<double>       normal;
    std::uniform_real_distribution<double> uniform(0, 2 * M_PI);
    double                                 sum2 = 0;
    for (unsigned int m = 1; m <= n; ++m)
      {
        const double g = normal(rng);
        modes.amplitude.push_back(flat ? (g < 0 ? -1.0 : 1.0) : g);
        modes.phase.push_back(random_phases ? uniform(rng) : 0.0);
        sum2 += modes.amplitude.back() * modes.amplitude.back();
      }
    if (sum2 > 0)
      {
        const double scale = rms / std::sqrt(sum2 / 2);
        for (double &v : modes.amplitude)
          v *= scale;
      }
    return modes;
  }

  namespace
  {
    /// z at x of the piecewise-linear profile through the sorted points,
    /// constant beyond the first and last.
    double piecewise_linear(const std::vector<double> &xs, const std::vector<double> &zs, const double x)
    {
      const auto it = std::upper_bound(xs.begin(), xs.end(), x);
      if (it == xs.begin())
        return zs.front();
      if (it == xs.end())
        return zs.back();
      const std::size_t k = std::size_t(it - xs.begin());
      const double      s = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
      return (1 - s) * zs[k - 1] + s * zs[k];
    }
  } // namespace

  std::vector<double> profile_cosine_modes(const std::vector<double> &x, const std::vector<double> &z,
                                           const double length, const unsigned int n_modes)
  {
    std::vector<double> a;
    if (x.empty())
      return a;
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](auto i, auto j) { return x[i] < x[j]; });
    std::vector<double> xs, zs;
    for (const auto i : order)
      xs.push_back(x[i]), zs.push_back(z[i]);
    const std::size_t   n = 4000;
    std::vector<double> zg(n);
    double              mean = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        zg[i] = piecewise_linear(xs, zs, (i + 0.5) * length / n);
        mean += zg[i] / n;
      }
    for (unsigned int m = 1; m <= n_modes; ++m)
      {
        double c = 0;
        for (std::size_t i = 0; i < n; ++i)
          c += (zg[i] - mean) * std::cos(M_PI * m * (i + 0.5) / n);
        a.push_back(2.0 * c / n);
      }
    return a;
  }
} // namespace granular::analysis
