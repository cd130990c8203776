#include <granular/analysis/linear_fit.h>
#include <granular/calibration/steady_state.h>
#include <granular/segregation/bed_mobility.h>

#include <numeric>

namespace granular::segregation
{
  double mean_height_without(const dem::ParticleSet &p, std::size_t excluded)
  {
    const double n = double(p.size() - (excluded < p.size() ? 1 : 0));
    double       z = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (i != excluded)
        z += p.x[i].z() / n;
    return z;
  }

  double mean_of_last(const std::vector<double> &x, std::size_t n)
  {
    return std::accumulate(x.end() - std::ptrdiff_t(n), x.end(), 0.0) / double(n);
  }

  double horizontal_diffusion(const std::vector<double> &t, const std::vector<double> &msd)
  {
    const std::ptrdiff_t    half = std::ptrdiff_t(t.size() / 2);
    const analysis::LineFit fit  = analysis::fit_line(std::vector<double>(t.begin() + half, t.end()),
                                                      std::vector<double>(msd.begin() + half, msd.end()));
    return fit.slope / 4;
  }

  double batch_drift(const std::vector<double> &y, std::size_t batches)
  {
    const calibration::BatchMeans b = calibration::batch_means(y, 0, y.size(), batches);
    return b.batch_values.back() - b.batch_values.front();
  }
} // namespace granular::segregation
