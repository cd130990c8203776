#ifndef granular_segregation_slow_drag_h
#define granular_segregation_slow_drag_h

/**
 * @file
 * Granular drag on an intruder in the slow-velocity regime, where friction
 * and gravity dominate and the drag does not depend on the intruder's speed
 * (Albert et al. 1999, 2001; thesis Eq. 4.5):
 *   F_d = β ρ_p g (y_b − y) d_I²,
 * the weight of a column of bed particles of cross-section ~d_I² above the
 * intruder. y_b is the bed's filling height and y the intruder's height,
 * so y_b − y is its depth. The thesis applies it to the relative speeds of
 * ~0.2 mm/s in its convecting vibrated bed, far below the ~28 mm/s where
 * the regime ends.
 */

#include <granular/segregation/bed.h>

namespace granular::segregation
{
  /// β [-] fitted by the thesis to the drag in its convecting vibrated bed
  /// (§4.4, Fig. 4.14).
  constexpr double slow_drag_coefficient_thesis = 0.59;

  /// Albert et al.'s coefficient η = B √(32π²/(27 e²)) [-] (Eq. 4.5) from
  /// the packing constant B > 0 and the restitution coefficient e in (0, 1].
  double albert_drag_coefficient(double packing_constant, double restitution);

  /// F_d = β ρ_p g (y_b − y) d_I² [N] (Eq. 4.5 with β for η, Eq. 4.14),
  /// directed up when the convection rises past the intruder; β ≥ 0,
  /// `bed_height` y_b [m] and `height` y [m] with y ≤ y_b.
  double slow_regime_drag(const Bed &bed, const Intruder &intruder, double coefficient,
                          double bed_height, double height);

  /**
   * The lift in a convecting dense bed, F_lift = F_b + F_d (Eq. 4.13–4.14):
   * the generalised Archimedean buoyancy with the intruder solid fraction
   * φ_I in (0, 1] plus the slow-regime drag. Independent of ρ_I: the
   * thesis' Fig. 4.15 checks that.
   */
  double convective_lift(const Bed &bed, const Intruder &intruder, double intruder_solid_fraction,
                         double coefficient, double bed_height, double height);
} // namespace granular::segregation

#endif
