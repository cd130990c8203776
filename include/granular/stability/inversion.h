#ifndef granular_stability_inversion_h
#define granular_stability_inversion_h

/**
 * @file
 * From measured instability figures back to continuum parameters.
 *
 * - viscosity_from_wavelength: Eq. 6.12 inverted for equal viscosities
 *   η_H = η_L = η (the thesis: λ_c = 66.7 mm, φ = 0.6 → η ≈ 1.95 Pa s).
 * - calibrate_viscosity_and_gravity: beyond the thesis. With the thesis' η
 *   and g = 9.81 m/s², Eq. 6.8 gives n(k_c) ≈ 12.5 1/s, while the simulated
 *   and measured growth rates are 1.67 and 1.75 1/s (docs/theory/stability.md): one
 *   parameter cannot fit both λ_c and n(k_c). Fitting (η, g_eff) to the pair
 *   with the exact relation Eq. 6.8 does. The physical reading: the gas
 *   carries most of the weight near minimum fluidisation, so the buoyancy
 *   that drives the instability is a fraction g_eff/g of the hydrostatic one.
 */

#include <granular/stability/floquet.h>
#include <granular/stability/layered_system.h>
#include <granular/stability/two_media.h>

namespace granular::stability
{
  /// η [Pa s] such that Eq. 6.12 gives λ_c [m] (η_H = η_L = η; media.eta_* ignored).
  double viscosity_from_wavelength(const TwoMedia &media, double lambda_c);

  /// The fastest-growing mode of the exact relation Eq. 6.8.
  struct FastestMode
  {
    double K = 0; ///< [1/m]
    double n = 0; ///< [1/s]
  };

  /// Maximises n(K) of Eq. 6.8 over K (requires η_H + η_L > 0).
  FastestMode fastest_mode_closed_form(const TwoMedia &media);

  struct Calibration
  {
    double eta   = 0; ///< [Pa s] η_H = η_L (or η_H with the ratio kept)
    double g_eff = 0; ///< [m/s^2]
    FastestMode check; ///< fastest mode of the calibrated media (reproduces the input)
  };

  /**
   * (η, g_eff) such that the fastest mode of Eq. 6.8 has wavelength λ_c [m]
   * (λ_c = 2π/K_c) and growth rate n_c [1/s]. The viscosity ratio
   * η_L/η_H of `media` is kept (equal if both are zero). Exact: Eq. 6.8 has
   * a single dimensionless form once lengths are scaled by (η²/(φρ_H)² g)^{1/3}
   * and times by (η/(φρ_H g²))^{1/3}, so the fastest mode of one reference
   * computation fixes both parameters in closed form.
   */
  Calibration calibrate_viscosity_and_gravity(const TwoMedia &media, double lambda_c, double n_c);

  /// What calibrate_box() found, and how.
  struct BoxCalibration
  {
    double       eta   = 0;    ///< [Pa s] η_H (η_L keeps the problem's ratio)
    double       g_eff = 0;    ///< [m/s^2] the driving gravity of the net weights
    double       n_c   = 0;    ///< [1/s] the fitted mode's rate, as recomputed
    double       curvature = 0; ///< d²n/d(ln K)² at K_c [1/s] (< 0: a maximum)
    unsigned int iterations = 0;
  };

  /**
   * (η, g_eff) such that the growth rate n(K) of `problem` — its finite
   * layers, walls, inertia and drag, and, when `vibration` has A > 0, the
   * Floquet exponent of the vibrated box (floquet.h) — has its maximum at
   * K_c = 2π/λ_c with the value n_c. The drag, densities and geometry
   * stay as given: only the viscosities (their ratio kept) and the driving
   * gravity are fitted. With drag or vibration the scaling argument of
   * calibrate_viscosity_and_gravity no longer holds, so this solves the two
   * conditions n(K_c) = n_c and ∂n/∂ln K (K_c) = 0 by Newton's method in
   * (ln η, ln g) with central differences, from `guess` (the drag-free
   * calibration if its fields are 0). NumericalFailure if it does not
   * converge (no interior maximum for these drags, e.g.).
   */
  BoxCalibration calibrate_box(const LayeredProblem &problem, double lambda_c, double n_c,
                               const Vibration &vibration = {}, Calibration guess = {});
} // namespace granular::stability

#endif
