// Koch–Hill gas drag on DEM particles: the vector form of the shared scalar
// correlation (fluidization/koch_hill.h).
#include <granular/core/errors.h>
#include <granular/dem/koch_hill_drag.h>
#include <granular/dem/particles.h>

#include <cmath>
#include <string>

namespace granular::dem
{
  Vector3 koch_hill_drag(double d, const Vector3 &u_p, const Vector3 &u_f, double phi, const GasProperties &gas)
  {
    const fluidization::DragCoefficients c = fluidization::koch_hill_coefficients(d, phi, gas);
    const Vector3                        w = u_f - u_p;
    const double                         volume = M_PI * d * d * d / 6;
    return volume * (c.a + c.b * w.norm()) * w;
  }

  std::function<Vector3(const ParticleSet &, std::size_t, double)> make_koch_hill_drag(const UniformGasFlow &flow)
  {
    if (!(flow.solid_fraction >= 0 && flow.solid_fraction < 1))
      throw InputError("Koch-Hill drag: solid fraction must lie in [0, 1), got " +
                       std::to_string(flow.solid_fraction));
    const Vector3 u_f = flow.superficial_velocity / (1 - flow.solid_fraction);
    return [flow, u_f](const ParticleSet &p, std::size_t i, double) {
      return koch_hill_drag(2 * p.radius[i], p.v[i], u_f, flow.solid_fraction, flow.gas);
    };
  }
} // namespace granular::dem
