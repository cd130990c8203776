#include <granular/core/errors.h>
#include <granular/dem/intruder_spring.h>

namespace granular::dem
{
  Vector3 IntruderSpring::force(const Vector3 &x) const
  {
    if (all_axes)
      return -stiffness * (x - anchor);
    Vector3 f  = Vector3::Zero();
    f[up]      = -stiffness * (x[up] - anchor[up]);
    return f;
  }

  double IntruderSpring::extension(const ParticleSet &particles) const
  {
    return particles.x[particle][up] - anchor[up];
  }

  std::size_t nearest_moving_particle(const DemSystem &system, const Vector3 &target, double *distance)
  {
    const ParticleSet &p    = system.particles();
    std::size_t        best = p.size();
    double             d    = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.moving(i))
        {
          const double r = system.domain().minimum_image(p.x[i] - target).norm();
          if (best == p.size() || r < d)
            best = i, d = r;
        }
    if (best == p.size())
      throw InputError("DEM intruder: the system has no moving particle to make the intruder from");
    if (distance)
      *distance = d;
    return best;
  }

  void attach_spring(DemSystem &system, const IntruderSpring &spring)
  {
    system.set_external_force([spring](const ParticleSet &ps, std::size_t i, double) {
      return i == spring.particle ? spring.force(ps.x[i]) : Vector3(Vector3::Zero());
    });
  }

  void grow_particle(DemSystem &system, std::size_t i, int species, double radius, unsigned stages,
                     const std::function<void()> &run_stage)
  {
    const double r0 = system.particles().radius[i];
    const unsigned n = radius > r0 && stages > 1 ? stages : 1;
    for (unsigned j = 1; j <= n; ++j)
      {
        system.resize_particle(i, species, r0 + (radius - r0) * double(j) / double(n));
        if (n > 1 && run_stage)
          run_stage();
      }
  }
} // namespace granular::dem
