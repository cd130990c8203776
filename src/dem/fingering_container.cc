#include <granular/dem/fingering_container.h>

#include <granular/dem/gas_mean_field.h>
#include <granular/dem/parameters.h>
#include <granular/dem/wall_motion.h>

#include <algorithm>
#include <cmath>

namespace granular::dem
{
  FingeringContainer build_fingering_container(const FingeringContainerGeometry &geometry,
                                               const DemParameters            &parameters)
  {
    const DemSystemOptions &settings = parameters.settings;
    const int          dim = settings.dimension, ua = dim == 2 ? 1 : 2;
    const double       d_max = std::max(parameters.sizes[0].largest(), parameters.sizes[1].largest());
    const double       bed   = geometry.bed_height();
    // Domain: the container [0, W] x [0, top] (x [0, depth] in 3D) plus
    // a margin below for the vibration; open at the top.
    const double top = 4 * bed + 20 * d_max;
    Domain       box;
    box.lo     = Vector3::Zero();
    box.hi     = Vector3::Zero();
    box.hi[0]  = geometry.width;
    box.lo[ua] = -geometry.vibration_amplitude - 2 * d_max;
    box.hi[ua] = top;
    if (dim == 3)
      box.hi[1] = geometry.depth;
    else
      box.lo[2] = -0.01, box.hi[2] = 0.01;
    FingeringContainer c{DemSystem(box, parameters.species, parameters.springs, parameters.model, settings)};
    c.top     = top;
    c.lo      = Vector3::Zero(), c.hi = box.hi;
    c.lo[ua]  = 0;
    if (dim == 2)
      c.lo[2] = box.lo[2], c.hi[2] = box.hi[2];
    add_box_walls(c.system, c.lo, c.hi, 0);
    // [m or m^2] The floor's extent: the width, times the depth in 3D.
    const double extent = dim == 2 ? geometry.width : geometry.width * geometry.depth;
    const double phi    = geometry.fill_fraction;
    c.light = {0, parameters.sizes[0], layer_count(phi, extent, geometry.light_height, parameters.sizes[0], dim)};
    c.heavy = {1, parameters.sizes[1], layer_count(phi, extent, geometry.heavy_height, parameters.sizes[1], dim)};
    c.bed.lo     = c.lo, c.bed.hi = c.hi;
    c.bed.speed  = 0.01;
    c.bed.layers = geometry.heavy_on_top ? std::vector<BedLayer>{c.light, c.heavy}
                                         : std::vector<BedLayer>{c.heavy, c.light};
    return c;
  }

  void start_vibration(DemSystem &system, const double amplitude, const double frequency, const int up)
  {
    const double period = frequency > 0 ? 1 / frequency : 0;
    if (period > 0)
      {
        const double dt      = system.time_step();
        const double t_start = std::ceil(system.time() / period) * period;
        run_interruptibly(system, std::size_t(std::max(0.0, std::ceil((t_start - system.time()) / dt))));
      }
    if (amplitude > 0 && frequency > 0)
      system.set_wall_motion(WallMotion::sinusoidal(amplitude, frequency, Vector3::Unit(up)));
  }

  double bulk_solid_fraction(const DemSystem &system, const GasMeanField &gas, const double fraction)
  {
    const int                   ua = up_axis(system);
    const GasMeanFieldOptions &gs = gas.settings();
    const ParticleSet          &p  = system.particles();
    double                      top = gs.lo[ua];
    for (std::size_t i = 0; i < p.size(); ++i)
      top = std::max(top, p.x[i][ua]);
    const double height = top - gs.lo[ua];
    const double dz     = (gs.hi[ua] - gs.lo[ua]) / double(gas.nz());
    double       sum    = 0;
    std::size_t  n      = 0;
    for (std::size_t k = 0; k < gas.nz() && double(k + 1) * dz < fraction * height; ++k)
      for (std::size_t j = 0; j < gas.ny(); ++j)
        for (std::size_t i = 0; i < gas.nx(); ++i)
          sum += gas.solid_fraction(i, j, k), ++n;
    return n > 0 ? sum / double(n) : 0.6;
  }
} // namespace granular::dem
