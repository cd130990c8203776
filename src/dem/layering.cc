#include <granular/core/errors.h>
#include <granular/dem/layering.h>

#include <cmath>
#include <vector>

namespace granular::dem
{
  Layering layering(const ParticleSet &p, int axis, double z_lo, double z_hi, double a_min, double a_max,
                    int samples)
  {
    if (!(a_min > 0.0) || !(a_max >= a_min) || samples < 2 || axis < 0 || axis > 2)
      throw InternalError("dem::layering: needs 0 < a_min <= a_max, samples >= 2 and an axis 0-2");
    std::vector<double> z;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.moving(i) && p.x[i][axis] >= z_lo && p.x[i][axis] <= z_hi)
        z.push_back(p.x[i][axis]);
    Layering best;
    best.count = z.size();
    if (z.empty())
      return best;
    for (int k = 0; k < samples; ++k)
      {
        const double a = a_min + (a_max - a_min) * double(k) / double(samples - 1);
        double       c = 0, s = 0;
        for (const double zi : z)
          {
            const double phase = 2.0 * M_PI * (zi - z_lo) / a;
            c += std::cos(phase);
            s += std::sin(phase);
          }
        const double order = std::sqrt(c * c + s * s) / double(z.size());
        if (order > best.order)
          {
            best.order   = order;
            best.spacing = a;
          }
      }
    return best;
  }
} // namespace granular::dem
