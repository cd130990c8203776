#ifndef granular_segregation_saffman_lift_h
#define granular_segregation_saffman_lift_h

/**
 * @file
 * van der Vaart et al. (2018)'s lift on an intruder in a dense chute flow,
 * a Saffman-type lift plus the generalised buoyancy (thesis Eq. 5.5–5.6,
 * Fig. 5.7):
 *   F_lift = F_saff + (φ/φ_I) ρ_p g V_I,
 *   F_saff = −a_0 b_0 I μ^{1/2} (d_p/d_I − 1) d_I²/d_p sgn(γ̇),
 *   I = γ̇ d_p / (P/ρ_p)^{1/2}.
 * For d_I > d_p and γ̇ > 0 the Saffman part lifts; it vanishes at
 * d_I = d_p. The thesis uses a_0 = 0.24 with b_0 = 130 (van der Vaart's)
 * and b_0 = 93 (its own refit to its chute, which the original overshoots).
 * The thesis gives no units for a_0 b_0; the formula is a force only if
 * their product is a force per length, and this module takes it as N/m.
 * Meant for shear-rate Reynolds numbers ≪ 1 and d_I/d_p ≲ 4 (beyond that
 * large intruders sink, which this form cannot produce).
 */

#include <granular/segregation/bed.h>

namespace granular::segregation
{
  struct SaffmanFit
  {
    double a0 = 0.24;  ///< a_0 [-]
    double b0 = 130.0; ///< b_0 [N/m] (see the file comment)

    /// The thesis' refit to its own chute (Fig. 5.7, dashed line).
    static SaffmanFit thesis() { return {0.24, 93.0}; }
  };

  /// The local flow the intruder sits in.
  struct ShearState
  {
    double inertial_number = 0.17;  ///< I [-], ≥ 0
    double friction        = 0.47;  ///< μ = |τ|/P [-], ≥ 0
    double shear_rate      = 100.0; ///< γ̇ [1/s]; only its sign enters F_saff
  };

  /// I = |γ̇| d_p / (P/ρ_p)^{1/2} [-] for the bed's d_p and ρ_p and P > 0 [Pa].
  double inertial_number(const Bed &bed, double shear_rate, double pressure);

  /// F_saff [N] (Eq. 5.5).
  double saffman_lift(const Bed &bed, const Intruder &intruder, const ShearState &flow,
                      const SaffmanFit &fit = {});

  /// F_saff + (φ/φ_I) ρ_p g V_I [N] (Eq. 5.5–5.6) with φ_I in (0, 1].
  double van_der_vaart_lift(const Bed &bed, const Intruder &intruder, const ShearState &flow,
                            double intruder_solid_fraction, const SaffmanFit &fit = {});
} // namespace granular::segregation

#endif
