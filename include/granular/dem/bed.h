#ifndef granular_dem_bed_h
#define granular_dem_bed_h

/**
 * @file
 * Building beds: the loose insertion lattice, the walls of a box, a layered
 * bed of several polydisperse species (e.g. heavy over light, the fingering
 * set-up) and its settling under gravity with damping.
 *
 * "Up" is the axis opposite to gravity: z for spheres in 3D, y for the 2D
 * runs (the particles live in the x-y plane there, so gravity does too). The
 * horizontal axes are the other in-plane ones (x and y in 3D, x in 2D).
 */

#include <granular/dem/material.h>
#include <granular/dem/system.h>

#include <functional>
#include <random>
#include <vector>

namespace granular::dem
{
  /**
   * A loose lattice of insertion sites: layers `spacing` apart along `up`,
   * the first at lo[up]; in each layer n_a = max(1, floor(L_a / spacing))
   * sites per horizontal axis a at lo_a + (a + 1/2) L_a / n_a, L_a = hi_a − lo_a.
   * Sites are ordered layer by layer, the last horizontal axis fastest: the
   * order and arithmetic of the insertion lattices of the dem_chute and
   * dem_shear_cell scenes, so they give the same positions bit for bit.
   */
  struct LooseLattice
  {
    Vector3 lo = Vector3::Zero(); ///< [m] horizontal start; lo[up] = first layer's centre
    Vector3 hi = Vector3::Ones(); ///< [m] horizontal end (hi[up] is not used)
    double  spacing   = 1e-3;     ///< [m] at least the largest diameter
    int     up        = 2;
    int     dimension = 3;        ///< 2: sites in the plane z = 0

    /// The horizontal axes (those < dimension other than up).
    std::vector<int> horizontal_axes() const;
    /// Sites per layer.
    std::size_t      per_layer() const;
    /// The first n sites (as many layers as needed).
    std::vector<Vector3> sites(std::size_t n) const;
    /// Centre height of layer k.
    double           layer_height(std::size_t k) const { return lo[up] + double(k) * spacing; }
  };

  /// The up axis of a system: opposite to its gravity's largest component
  /// (2 = z for the default gravity). InputError without gravity.
  int up_axis(const DemSystem &system);

  /**
   * Plane walls on the faces lo and hi of every non-periodic axis of the
   * system's domain that is in the particles' space (x, y in 2D), except the
   * top face hi[up] unless `lid`. The walls stand at `lo`, `hi` (the
   * container, which may be smaller than the domain: a vibrated container
   * needs a margin of its amplitude), made of `species`, normals inwards.
   * Returns the wall indices.
   */
  std::vector<std::size_t> add_box_walls(DemSystem &system, const Vector3 &lo, const Vector3 &hi,
                                         int species = 0, bool lid = false);

  /// The fixed plane wall on face `side` (−1: lo, +1: hi) of `axis` of the
  /// box [lo, hi], normal inwards, made of `species` (add_box_walls' walls).
  PlaneWall box_face_wall(int axis, int side, const Vector3 &lo, const Vector3 &hi, int species);

  /// One layer of a bed: `count` particles of `species` with diameters of `size`.
  struct BedLayer
  {
    int         species = 0;
    SpeciesSize size;
    std::size_t count = 0;
  };

  /// How many particles of `size` fill a layer of `thickness` [m] at solid
  /// fraction `phi` over the horizontal `extent` [m², or m in 2D]:
  /// round(phi extent thickness / mean volume (area)).
  std::size_t layer_count(double phi, double extent, double thickness, const SpeciesSize &size,
                          int dimension);

  /**
   * A bed of layers, the first at the bottom, inserted on loose lattices
   * (spacing `spacing_factor` × the layer's largest diameter) between
   * `lo` and `hi` (horizontal extent; lo[up] is the floor) of the system's
   * up axis, each layer above the previous one, with random velocities of
   * magnitude up to `speed` [m/s] per component (in the plane in 2D).
   */
  struct LayeredBed
  {
    std::vector<BedLayer> layers;
    Vector3               lo = Vector3::Zero();
    Vector3               hi = Vector3::Ones();
    double                spacing_factor = 1.05;
    double                speed          = 0.0;
  };

  /// Where the layers went: particle indices [first[k], first[k] + count[k]).
  struct BedInsertion
  {
    std::vector<std::size_t> first, count;
    double                   top = 0.0; ///< [m] highest particle top along up
  };

  /**
   * Adds the particles of a LayeredBed to `system` (draws the diameters and
   * velocities from `rng`, layer by layer). InputError if the lattice does
   * not fit below the domain's top along up or `hi` is not above `lo`.
   */
  BedInsertion insert_layered_bed(DemSystem &system, const LayeredBed &bed, std::mt19937_64 &rng);

  /**
   * Settling: a background drag −β m v (LIGGGHTS `fix viscous`; added to
   * any external force the system has) damps the fall and the creep of a
   * frictional packing; the system runs in chunks of `check_interval` until,
   * after `minimum_time`, the translational kinetic energy is below
   * `kinetic_threshold` × Σ m_i |g| d_i (each particle's weight times its
   * diameter), or `maximum_time` has passed. Then the drag is removed and
   * the bare packing runs `relax_time` more (a static packing under gravity
   * and contacts alone). Spin is not counted: a rattler keeps spinning.
   */
  struct SettleOptions
  {
    double drag_rate         = 30.0;  ///< [1/s] β
    double kinetic_threshold = 1e-10; ///< [-]
    double check_interval    = 0.02;  ///< [s]
    double minimum_time      = 0.1;   ///< [s] from the call on
    double maximum_time      = 4.0;   ///< [s] from the call on
    double relax_time        = 0.05;  ///< [s] without drag at the end
    /// Called after every check with the settling time so far [s] and the
    /// kinetic ratio: a scene's progress line (it may throw to stop).
    std::function<void(double, double)> on_check;
  };

  struct SettleResult
  {
    bool   settled       = false; ///< threshold reached before maximum_time
    double time          = 0.0;   ///< [s] spent with the drag
    double kinetic_ratio = 0.0;   ///< KE / Σ m |g| d at the end (after the relaxation)
  };

  /// Kinetic energy of translation over Σ m_i |g| d_i of the moving particles.
  double kinetic_ratio(const DemSystem &system);

  /// Stops a settling within a few steps of a SIGINT/SIGTERM (throws
  /// Interrupted, core/interrupt.h), not only at its next check.
  SettleResult settle(DemSystem &system, const SettleOptions &options = {});

  /// `system.run(n_steps)` in pieces of interrupt_poll_steps, polling for
  /// a stop request (throw_if_interrupted) between them: a long run of a
  /// large system answers a signal within about a second. The same bits as
  /// one run(n_steps).
  void run_interruptibly(DemSystem &system, std::size_t n_steps);
  constexpr std::size_t interrupt_poll_steps = 10;
} // namespace granular::dem

#endif
