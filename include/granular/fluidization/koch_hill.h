#ifndef granular_fluidization_koch_hill_h
#define granular_fluidization_koch_hill_h

/**
 * @file
 * The Koch–Hill drag correlation for gas flowing through a dense bed
 * (Hill, Koch & Ladd 2001; Benyahia et al. 2006; thesis Eq. 2.20–2.24), as
 * plain functions of scalars: the one implementation that the DEM module's
 * particle drag (dem/koch_hill_drag.h) and the continuum's gas support
 * (fluidization_model.h) both use.
 *
 * Drag per particle volume for an interstitial slip speed w = |u_f − u_p|:
 *
 *   f / V = 18 μ_f ε² / d² (F0(φ) + ½ F3(φ) Re) w,   Re = ε ρ_f w d / μ_f,
 *
 *   F0 = (1 + 3 sqrt(φ/2) + (135/64) φ ln φ + 16.14 φ)
 *        / (1 + 0.681 φ − 8.48 φ² + 8.16 φ³)          for φ < 0.4,
 *   F0 = 10 φ / ε³                                    for φ ≥ 0.4,
 *   F3 = 0.0673 + 0.212 φ + 0.0232 / ε⁵,
 *
 * φ the solid and ε = 1 − φ the gas fraction. The thesis writes F3's last
 * term 0.232/ε²; we follow the published correlation (docs/theory/dem.md).
 */

namespace granular::fluidization
{
  struct GasProperties
  {
    double viscosity = 1.8e-5; ///< μ_f [Pa s] (air, 20 °C)
    double density   = 1.2;    ///< ρ_f [kg/m^3]
  };

  /// F0(φ), F3(φ); φ in [0, 1) (InputError otherwise).
  double koch_hill_f0(double solid_fraction);
  double koch_hill_f3(double solid_fraction);

  /// f/V = (a + b w) w: the Re-independent part a [kg/(m^3 s)] and the
  /// coefficient b [kg/m^4] of the slip speed, for grains of diameter d.
  struct DragCoefficients
  {
    double a = 0, b = 0;
  };
  DragCoefficients koch_hill_coefficients(double diameter, double solid_fraction, const GasProperties &gas);

  /// Drag per particle volume [N/m^3] at the interstitial slip speed w [m/s].
  double koch_hill_drag_per_volume(double diameter, double solid_fraction, double slip_speed,
                                   const GasProperties &gas);

  /**
   * Superficial gas velocity U [m/s] at which the drag on grains at rest
   * carries their buoyant weight (ρ_p − ρ_f) g: the minimum fluidization
   * velocity of a bed of solid fraction φ (positive root of (a + b w) w =
   * (ρ_p − ρ_f) g, w = U/ε).
   */
  double minimum_fluidization_velocity(double diameter, double particle_density, double solid_fraction,
                                       double gravity, const GasProperties &gas);

  /**
   * The share s ∈ [0, 1] of a resting bed's weight that an upward gas flow
   * of superficial velocity U carries, per particle volume
   * (ρ_f g + f(U/ε)/ε)/(ρ_p g), capped at 1: the gas' own buoyancy, the drag
   * f, and the part of the gas' pressure gradient that the grains feel too
   * (ε ∇p = φ f in the pores, so the two together are f/ε). This is the
   * force the DEM's mean-field gas (dem/gas_mean_field.h) puts on a grain
   * at rest, and a packed bed's pressure drop is Carman–Kozeny's. s = 1 at
   * U = minimum_fluidization_velocity(d, ρ_p, φ, g ε): the bed beyond it is
   * fluidized (all carried).
   */
  double gas_support_fraction(double diameter, double particle_density, double solid_fraction, double gravity,
                              double superficial_velocity, const GasProperties &gas);
} // namespace granular::fluidization

#endif
