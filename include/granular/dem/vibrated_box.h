#ifndef granular_dem_vibrated_box_h
#define granular_dem_vibrated_box_h

/**
 * @file
 * The side-wall-vibrated box of thesis ch. 4 (Fig. 4.1): a fixed floor and
 * four side walls vibrated sinusoidally in the horizontal plane, opposite
 * walls in antiphase (both move in together), adjacent walls out of phase
 * by π. With container [lo, hi] the x walls stand at lo_x + A sin(ωt) and
 * hi_x − A sin(ωt), the y walls at lo_y − A sin(ωt) and hi_y + A sin(ωt),
 * so the cross-section (L_x − 2A sin ωt)(L_y + 2A sin ωt) changes only by
 * O(A²) over a cycle (the thesis: ±0.07 %) and drives no convection by
 * itself. The walls are made of `species`; their friction with the bed is
 * set by the caller (DemSystem::set_pair_friction): 0 is the thesis'
 * convection-free box, a finite value lets the walls drag the bed.
 */

#include <granular/dem/system.h>

#include <vector>

namespace granular::dem
{
  struct SideVibration
  {
    double amplitude = 1e-3; ///< [m] A, > 0
    double frequency = 44.6; ///< [Hz] f, > 0

    /// Γ = A ω² / g [-] for gravity of magnitude g.
    double peak_acceleration(double g) const;
    /// The frequency at which A gives Γ: f = sqrt(Γ g / A) / 2π [Hz].
    static double frequency_for(double amplitude, double gamma, double g);
  };

  /**
   * Adds the floor (fixed, at lo_z, normal +z) and the four vibrated side
   * walls of the header to `system` (gravity along −z, no lid). The
   * domain must hold the walls' excursion: lo_a − A and hi_a + A inside it
   * along x and y, else InputError. Returns the wall indices, floor first.
   */
  std::vector<std::size_t> add_side_vibrated_box(DemSystem &system, const Vector3 &lo, const Vector3 &hi,
                                                 const SideVibration &vibration, int species);

  /// The box the system's walls bound at time t along every axis they are
  /// normal to (axis-aligned walls only; an axis without a wall on a side
  /// keeps `lo` or `hi` there).
  struct AxisBox
  {
    Vector3 lo, hi;
  };
  AxisBox wall_bounds(const DemSystem &system, double t, const Vector3 &lo, const Vector3 &hi);

  /**
   * The fluidization measure of the box: the mean-square displacements of
   * the bed's moving particles (all but one, the intruder) from where each
   * was when the tracker was made, horizontal ⟨Δx² + Δy²⟩ and vertical
   * ⟨Δz²⟩ [m²], over the whole bed and split by where a particle was then:
   * the centre (farther than `margin` from every side wall at rest, [lo, hi]
   * along x and y) and the near-wall ring, and their mean rise ⟨Δz⟩ (a
   * roll down the centre and up the walls, or the reverse). A caged packing keeps its MSD at the cage's size
   * and the walls' periodic push (≲ A²) however long the window; a
   * fluidized one grows it linearly in time (docs/theory/segregation.md,
   * "The vibrated-box scene").
   */
  class BedDisplacement
  {
  public:
    struct Region
    {
      double      horizontal = 0.0; ///< [m²] ⟨Δx² + Δy²⟩
      double      vertical   = 0.0; ///< [m²] ⟨Δz²⟩
      double      rise       = 0.0; ///< [m] ⟨Δz⟩: with the other region's, the bed's convection
      std::size_t count      = 0;
    };
    struct Sample
    {
      Region all, centre, wall;
    };

    /// Tracks every moving particle but `excluded` (p.size(): none).
    BedDisplacement(const ParticleSet &particles, std::size_t excluded, const Vector3 &lo, const Vector3 &hi,
                    double margin);
    Sample measure(const ParticleSet &particles) const;

  private:
    std::vector<std::size_t> index;
    std::vector<Vector3>     reference;
    std::vector<bool>        in_centre;
  };
} // namespace granular::dem

#endif
