#ifndef granular_calibration_bagnold_fit_h
#define granular_calibration_bagnold_fit_h

/**
 * @file
 * The Bagnold shape of a steady chute profile: a least-squares fit of
 *
 *     u(z) = u_0 + A [1 − (1 − (z − z_base)/H)^{3/2}]
 *
 * (slip u_0, amplitude A, surface velocity u_s = u_0 + A) to measured
 * points, by the module's Levenberg–Marquardt solver, and the inertial
 * number the amplitude implies, I = (3/2) A d / (sqrt(φ g cosθ) H^{3/2})
 * (docs/theory/dem.md §11).
 */

#include <string>
#include <vector>

namespace granular::calibration
{
  struct BagnoldFit
  {
    double      slip             = 0.0; ///< [m/s] u_0
    double      amplitude        = 0.0; ///< [m/s] A
    double      surface_velocity = 0.0; ///< [m/s] u_0 + A
    double      residual_rms     = 0.0; ///< [m/s] sqrt(χ²/n)
    double      residual_max     = 0.0; ///< [m/s]
    std::size_t n_points         = 0;   ///< points in the fit window
    bool        converged        = false;
    std::string reason;                 ///< the solver's, if not converged
  };

  /// The shape 1 − (1 − (z − z_base)/H)^{3/2}, 1 above the surface.
  double bagnold_shape(double z, double z_base, double depth);

  /**
   * Fits the points (z_k, u_k) with z_lo ≤ z_k ≤ z_hi, started at u_0 = 0,
   * A = max u. Fewer than 4 points in the window: n_points says so and
   * converged is false (nothing fitted).
   */
  BagnoldFit fit_bagnold_profile(const std::vector<double> &z, const std::vector<double> &u, double z_base,
                                 double depth, double z_lo, double z_hi);

  /// I = (3/2) A d / (sqrt(φ g cosθ) H^{3/2}), θ in radians.
  double bagnold_inertial_number(double amplitude, double grain_diameter, double solid_fraction, double gravity,
                                 double inclination, double depth);
} // namespace granular::calibration

#endif
