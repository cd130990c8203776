#include <granular/core/errors.h>
#include <granular/segregation/intruder_voronoi.h>

namespace granular::segregation
{
  IntruderVoronoi intruder_voronoi(const VoronoiTessellation &tessellation, std::size_t intruder, double distance)
  {
    if (intruder >= tessellation.cells.size())
      throw InputError("intruder_voronoi: intruder " + std::to_string(intruder) + " is not a particle of the tessellation");
    const VoronoiCell &cell = tessellation.cells[intruder];
    IntruderVoronoi    v;
    v.voronoi_volume    = cell.volume;
    v.intruder_fraction = cell.solid_fraction;
    v.shell_fraction    = shell_solid_fraction(tessellation, intruder);
    v.local_fraction    = solid_fraction_within(tessellation, intruder, distance);
    return v;
  }

  double region_solid_fraction(const VoronoiTessellation &tessellation,
                               const std::function<bool(const std::array<double, 3> &)> &inside,
                               std::size_t excluded)
  {
    double solid = 0.0, total = 0.0;
    for (std::size_t j = 0; j < tessellation.cells.size(); ++j)
      if (j != excluded && inside(tessellation.centres[j]))
        {
          solid += tessellation.cells[j].particle_volume;
          total += tessellation.cells[j].volume;
        }
    if (!(total > 0.0))
      throw InputError("region_solid_fraction: no particle lies in the region");
    return solid / total;
  }
} // namespace granular::segregation
