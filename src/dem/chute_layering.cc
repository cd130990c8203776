#include <granular/dem/chute.h>

namespace granular::dem
{
  std::array<Layering, 2> chute_layering(const ParticleSet &particles, double z_base, double margin, double top,
                                         double diameter)
  {
    const double d = diameter;
    return std::array<Layering, 2>{{layering(particles, 2, z_base, z_base + margin, 0.6 * d, 1.2 * d, 121),
                                    layering(particles, 2, z_base + margin, top - margin, 0.6 * d, 1.2 * d, 121)}};
  }
} // namespace granular::dem
