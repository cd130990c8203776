#ifndef granular_segregation_buoyancy_h
#define granular_segregation_buoyancy_h

/**
 * @file
 * Granular buoyancy of a single intruder in a dense bed (thesis ch. 4), in
 * three forms that agree when the pressure is hydrostatic:
 *   classic Archimedes      F_b = φ ρ_p g V_I                  (Eq. 5.3)
 *   generalised Archimedes  F_b = (φ/φ_I) ρ_p g V_I = φ ρ_p g Ṽ_I (Eq. 4.4)
 *   hydrostatic             F_b = −(∂P/∂y) Ṽ_I                (Eq. 4.12)
 * with Ṽ_I = V_I/φ_I the intruder's Voronoi volume and φ_I its own solid
 * fraction. The classic form gives a bed particle (d_I = d_p, ρ_I = ρ_p)
 * only φ of its weight, so it would sink in its own bed; the generalised
 * form repairs that because φ_I → φ as d_I → d_p, and tends to the classic
 * form as φ_I → 1 for d_I ≫ d_p.
 */

#include <granular/segregation/bed.h>

namespace granular::segregation
{
  /**
   * The exponent c of the fit φ_I = (φ − 1)(d_I/d_p)^c + 1 (Eq. 4.4). The
   * thesis' own fit for its vibrated bidisperse bed is c = −1.2 (§4.4,
   * Fig. 4.8) and it attributes c = −1.35 to van der Vaart et al. (2018)
   * for sheared monodisperse flows; elsewhere (§4.2, Fig. 4.13) it writes
   * the two the other way round — see docs/theory/segregation.md.
   */
  struct SolidFractionFit
  {
    double exponent = -1.2; ///< c [-], < 0

    static SolidFractionFit vibrated() { return {-1.2}; }
    static SolidFractionFit sheared() { return {-1.35}; }
  };

  /// φ_I = (φ − 1)(d_I/d_p)^c + 1 [-] (Eq. 4.4): φ at d_I = d_p, → 1 for
  /// d_I ≫ d_p. Fitted for d_I ≥ d_p only, so a smaller intruder throws
  /// InputError, as do c ≥ 0 and an invalid bed or intruder.
  double intruder_solid_fraction(const Bed &bed, const Intruder &intruder,
                                 const SolidFractionFit &fit = {});

  /// φ_I = V_I / Ṽ_I [-] from a measured Voronoi volume Ṽ_I [m^3] (≥ V_I).
  double intruder_solid_fraction(const Intruder &intruder, double voronoi_volume);

  /// F_b = φ ρ_p g V_I [N] (classic Archimedes, Eq. 5.3).
  double classic_archimedean_buoyancy(const Bed &bed, const Intruder &intruder);

  /// F_b = (φ/φ_I) ρ_p g V_I [N] (Eq. 4.4), φ_I in (0, 1] from either
  /// intruder_solid_fraction.
  double generalised_archimedean_buoyancy(const Bed &bed, const Intruder &intruder,
                                          double intruder_solid_fraction);

  /**
   * F_b = −(∂P/∂y) V [N] (Eq. 4.12), with y pointing up (against gravity)
   * so that the hydrostatic P(y) = φρ_p g (h − y) gives an upward force;
   * `volume` [m^3] is the Voronoi volume Ṽ_I as in the thesis (then it
   * equals the generalised form) or V_I (then the classic one).
   * `pressure_gradient` [Pa/m] may have either sign.
   */
  double hydrostatic_buoyancy(double pressure_gradient, double volume);
} // namespace granular::segregation

#endif
