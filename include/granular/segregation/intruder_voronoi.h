#ifndef granular_segregation_intruder_voronoi_h
#define granular_segregation_intruder_voronoi_h

/**
 * @file
 * What the Voronoi tessellation of a packing (voronoi.h) says about one
 * intruder in it (thesis §4.4, Fig. 4.8): its Voronoi volume Ṽ_I, its own
 * solid fraction φ_I = V_I/Ṽ_I, and the solid fraction of the bed around
 * it (its first shell, and the particles within a distance), beside the
 * bulk solid fraction of a region of the box away from walls and surface.
 */

#include <granular/segregation/voronoi.h>

#include <array>
#include <cstddef>
#include <functional>

namespace granular::segregation
{
  struct IntruderVoronoi
  {
    double voronoi_volume        = 0.0; ///< Ṽ_I [m^3]
    double intruder_fraction     = 0.0; ///< φ_I = V_I/Ṽ_I [-]
    double shell_fraction        = 0.0; ///< φ over the first shell [-] (shell_solid_fraction)
    double local_fraction        = 0.0; ///< φ over the centres within the distance [-]
  };

  /// The intruder's cell and its neighbourhood within `distance` [m] (> 0)
  /// of its centre; InputError as shell_solid_fraction and
  /// solid_fraction_within.
  IntruderVoronoi intruder_voronoi(const VoronoiTessellation &tessellation, std::size_t intruder,
                                   double distance);

  /// Σ V_j / Σ Ṽ_j over the particles j ≠ `excluded` whose centres satisfy
  /// `inside` [-]; InputError if none does.
  double region_solid_fraction(const VoronoiTessellation &tessellation,
                               const std::function<bool(const std::array<double, 3> &)> &inside,
                               std::size_t excluded);
} // namespace granular::segregation

#endif
