#ifndef granular_dem_fingering_container_h
#define granular_dem_fingering_container_h

/**
 * @file
 * The vibrated, gas-fluidized container of the dem_fingering scene (thesis
 * ch. 6, docs/theory/dem_fingering.md): side walls and a floor around
 * [0, width] (x [0, depth] in 3D), open at the top, in a domain with room
 * below the floor for the vibration; two layers of species 0 (light-large)
 * and 1 (heavy-small), one over the other, inserted on loose lattices
 * (bed.h); the vibration started at a zero of its offset once the bed has
 * settled, and the settled bulk solid fraction the gas model sees.
 */

#include <granular/dem/bed.h>
#include <granular/dem/system.h>

namespace granular::dem
{
  class GasMeanField;
  struct DemParameters;

  /// The container and its two layers [m].
  struct FingeringContainerGeometry
  {
    double width = 0.2, depth = 0.01;              ///< l_x; l_y with Dimension = 3
    double light_height = 0.1, heavy_height = 0.1; ///< settled thickness of each layer
    double fill_fraction       = 0.6;              ///< [-] turns the heights into particle counts
    bool   heavy_on_top        = true;
    double vibration_amplitude = 0.0;              ///< room below the floor

    double bed_height() const { return light_height + heavy_height; }
  };

  /// What build_fingering_container() made.
  struct FingeringContainer
  {
    DemSystem  system;
    Vector3    lo = Vector3::Zero(), hi = Vector3::Zero(); ///< [m] the walls' box (floor lo[up] = 0)
    double     top = 0.0;   ///< [m] the domain's top along up
    LayeredBed bed;         ///< the two layers, the bottom one first (not inserted)
    BedLayer   light, heavy;
  };

  /**
   * The domain [0, width] x [−amplitude − 2 d_max, 4 h + 20 d_max] along up
   * (h the bed height, d_max the largest diameter of species 0 and 1; x
   * [0, depth] in 3D, z [−0.01, 0.01] in 2D), the system of `parameters`,
   * its box walls (bed.h, no lid, species 0) around [0, width] x [0, top],
   * and the bed's layers: layer_count() particles of each species at the
   * fill fraction over the floor, at speed 0.01 m/s. Insert them with
   * insert_layered_bed(system, bed, rng) (a resumed run loads them instead).
   */
  FingeringContainer build_fingering_container(const FingeringContainerGeometry &geometry,
                                               const DemParameters            &parameters);

  /**
   * Starts the container's sinusoidal vibration of `amplitude` [m] and
   * `frequency` [1/s] along axis `up` at a zero of its offset (WallMotion
   * uses the system's time): with a frequency > 0, runs the bed (at rest)
   * in steps of the system's time step to the next whole period
   * (run_interruptibly), then, with an amplitude > 0 too, sets the wall
   * motion.
   */
  void start_vibration(DemSystem &system, double amplitude, double frequency, int up);

  /**
   * The bulk solid fraction of the gas model (3D-equivalent for disks):
   * the mean φ of the cells of `gas` (after its update()) whose top lies
   * below `fraction` of the height of the highest particle centre above
   * the grid's floor; 0.6 if no cell does.
   */
  double bulk_solid_fraction(const DemSystem &system, const GasMeanField &gas, double fraction = 0.8);
} // namespace granular::dem

#endif
