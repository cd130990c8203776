#ifndef granular_segregation_guillard_lift_h
#define granular_segregation_guillard_lift_h

/**
 * @file
 * Guillard, Forterre & Pouliquen (2016)'s scaling of the segregation force
 * on a disk in a 2D dense shear flow (thesis Eq. 4.3 and 5.4):
 *   F_lift = −(π d_I²/4) (𝓕 ∂P/∂y + 𝓖 ∂|τ|/∂y),
 * a buoyancy-like response to the gradients of pressure and of shear
 * stress. 𝓕 and 𝓖 are empirical functions of μ = |τ|/P and d_I/d_p; the
 * thesis gives neither their form beyond "exponential" nor their constants,
 * so the caller supplies their values. π d_I²/4 is the disk's area: with
 * 2D stresses [N/m] the result is a force [N], with 3D stresses [Pa] a
 * force per unit depth [N/m]. With 𝓖 = 0, 𝓕 = 1 it is Archimedes for the
 * disk. y points up, against gravity.
 */

namespace granular::segregation
{
  struct GuillardCoefficients
  {
    double pressure_factor     = 1.0; ///< 𝓕(μ, d_I/d_p) [-]
    double shear_stress_factor = 0.0; ///< 𝓖(μ, d_I/d_p) [-]
  };

  /// F_lift (see the file comment) for a disk of diameter d_I > 0 [m] and
  /// the gradients ∂P/∂y and ∂|τ|/∂y [Pa/m, or N/m² in 2D], finite.
  double guillard_lift(double intruder_diameter, const GuillardCoefficients &coefficients,
                       double pressure_gradient, double shear_stress_gradient);
} // namespace granular::segregation

#endif
