// Checks of the box a StokesProblem meshes (no deal.II).
#include <granular/continuum/box_geometry.h>
#include <granular/core/errors.h>

#include <string>

namespace granular::continuum
{
  void BoxGeometry::validate(unsigned int dim) const
  {
    const bool from_file = !mesh_file.empty();
    if (lower.size() != dim || upper.size() != dim || (!from_file && repetitions.size() != dim))
      throw InputError("box geometry: lower, upper and repetitions need " + std::to_string(dim) + " entries");
    for (unsigned int k = 0; k < dim; ++k)
      {
        if (!(upper[k] > lower[k]))
          throw InputError("box geometry: upper corner must exceed the lower one along axis " + std::to_string(k));
        if (!from_file && repetitions[k] < 1)
          throw InputError("box geometry: repetitions must be >= 1 along axis " + std::to_string(k));
      }
    if (global_refinements > 12)
      throw InputError("box geometry: global refinements must be in 0..12");
  }
} // namespace granular::continuum
