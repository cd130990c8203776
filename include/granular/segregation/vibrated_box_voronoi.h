#ifndef granular_segregation_vibrated_box_voronoi_h
#define granular_segregation_vibrated_box_voronoi_h

/**
 * @file
 * One radical Voronoi tessellation of a side-wall vibrated box's packing
 * (dem_intruder_vibrated, docs/theory/segregation.md, "The vibrated-box
 * scene"), in the box the walls make at that instant: the intruder's own
 * φ_I = V_I/Ṽ_I, the φ of its first shell and of the spheres near it, the
 * bulk φ away from the side walls, the floor and the surface, and the
 * filling height y_b = Σ V / (φ_bulk L_x L_y) that the bulk φ implies.
 */

#include <granular/dem/system.h>

#include <cstddef>

namespace granular::segregation
{
  /// Where the frame looks, in metres.
  struct VibratedBoxVoronoiOptions
  {
    double particle_diameter = 0; ///< d_p: the bulk's margins are 2 d_p
    double fill_height       = 0; ///< nominal filling height: the bulk ends 2 d_p below it
    double local_distance    = 0; ///< the local φ is over the centres within r_I + this
  };

  struct VibratedBoxVoronoiFrame
  {
    double voronoi_volume       = 0; ///< Ṽ_I [m^3]
    double intruder_fraction    = 0; ///< φ_I [-]
    double shell_fraction       = 0; ///< φ of the first shell [-]
    double local_fraction       = 0; ///< φ within r_I + local_distance [-]
    double bulk_fraction        = 0; ///< φ of the bulk [-]
    double filling_height       = 0; ///< y_b [m]
  };

  /// The frame of `system` now, `intruder` the index of the intruder.
  VibratedBoxVoronoiFrame vibrated_box_voronoi(const dem::DemSystem &system, std::size_t intruder,
                                               const VibratedBoxVoronoiOptions &options);
} // namespace granular::segregation

#endif
