#ifndef granular_segregation_bed_h
#define granular_segregation_bed_h

/**
 * @file
 * The two bodies every segregation model speaks of: a bed of equal
 * particles and one spherical intruder in it (thesis ch. 4 and 5). The
 * models only need their bulk numbers, so these are plain values; the
 * forces of the other headers are components along the direction opposite
 * to the gravity the bed feels (up, +y).
 */

namespace granular::segregation
{
  struct Bed
  {
    double solid_fraction    = 0.55;   ///< φ [-] bulk solid fraction, in (0, 1]
    double particle_density  = 2500.0; ///< ρ_p [kg/m^3] of the bed particles
    double particle_diameter = 5e-3;   ///< d_p [m] of the bed particles
    /// g [m/s^2]: the component of gravity normal to the flow (g cos θ on a
    /// chute inclined at θ, the thesis' g_y); the whole g in a vibrated box.
    double gravity = 9.81;

    /// Bulk density φρ_p [kg/m^3].
    double bulk_density() const { return solid_fraction * particle_density; }

    /// Throws InputError naming `function`, the entry and its allowed range
    /// unless 0 < φ ≤ 1, ρ_p > 0, d_p > 0, g > 0, all finite.
    void validate(const char *function) const;
  };

  struct Intruder
  {
    double diameter = 1e-2;   ///< d_I [m]
    double density  = 2500.0; ///< ρ_I [kg/m^3]

    /// V_I = π d_I³/6 [m^3], the intruder's own (not its Voronoi) volume.
    double volume() const;
    /// Weight m_I g = ρ_I V_I g [N] under the bed's gravity.
    double weight(const Bed &bed) const;
    /// d_I/d_p [-].
    double size_ratio(const Bed &bed) const { return diameter / bed.particle_diameter; }
    /// ρ_I/ρ_p [-].
    double density_ratio(const Bed &bed) const { return density / bed.particle_density; }

    /// Throws InputError naming `function`, the entry and its allowed range
    /// unless d_I > 0 and ρ_I > 0, both finite.
    void validate(const char *function) const;
  };
} // namespace granular::segregation

#endif
