#include <granular/dem/vibrated_box.h>
#include <granular/segregation/intruder_voronoi.h>
#include <granular/segregation/vibrated_box_voronoi.h>
#include <granular/segregation/voronoi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace granular::segregation
{
  VibratedBoxVoronoiFrame vibrated_box_voronoi(const dem::DemSystem &sys, std::size_t i_I,
                                               const VibratedBoxVoronoiOptions &o)
  {
    const auto  &p = sys.particles();
    const double D = o.particle_diameter, r_I = p.radius[i_I];
    std::vector<std::array<double, 3>> centres(p.size());
    std::vector<double>                radii(p.size());
    double                             top = 0, solid = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        centres[i] = {{p.x[i].x(), p.x[i].y(), p.x[i].z()}};
        radii[i]   = p.radius[i];
        top        = std::max(top, p.x[i].z() + p.radius[i]);
        solid += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
      }
    const dem::AxisBox walls = dem::wall_bounds(sys, sys.time(), dem::Vector3::Zero(), dem::Vector3(0, 0, top + D));
    VoronoiBox         vb;
    for (int a = 0; a < 3; ++a)
      {
        vb.lower[a] = walls.lo[a], vb.upper[a] = walls.hi[a];
        for (const auto &c : centres) // a centre pushed a hair past a wall stays in the box
          vb.lower[a] = std::min(vb.lower[a], c[a]), vb.upper[a] = std::max(vb.upper[a], c[a]);
      }
    const VoronoiTessellation tess = voronoi_tessellation(vb, centres, radii);
    const IntruderVoronoi     v    = intruder_voronoi(tess, i_I, r_I + o.local_distance);
    const double              h    = o.fill_height;
    const double bulk = region_solid_fraction(
      tess,
      [&](const std::array<double, 3> &c) {
        return c[0] > walls.lo.x() + 2 * D && c[0] < walls.hi.x() - 2 * D && c[1] > walls.lo.y() + 2 * D &&
               c[1] < walls.hi.y() - 2 * D && c[2] > 2 * D && c[2] < h - 2 * D;
      },
      i_I);
    const double area = (walls.hi.x() - walls.lo.x()) * (walls.hi.y() - walls.lo.y());
    return {v.voronoi_volume, v.intruder_fraction, v.shell_fraction, v.local_fraction, bulk, solid / (bulk * area)};
  }
} // namespace granular::segregation
