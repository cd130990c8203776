#ifndef granular_analysis_interface_seed_h
#define granular_analysis_interface_seed_h

/**
 * @file
 * The modes an initial interface is seeded with: random modes of a given
 * RMS, and the cosine modes of a measured profile (a DEM run's interface,
 * say) between walls. The scenes add these to the flat interface; the
 * analysis of interface.h and spectrum.h reads the same modes back.
 */

#include <vector>

namespace granular::analysis
{
  /// Amplitudes a_m [m] and phases [rad] of modes m = 1..n.
  struct InterfaceModes
  {
    std::vector<double> amplitude;
    std::vector<double> phase;
  };

  /**
   * n modes with Gaussian coefficients (or their signs, ±1, when `flat`: the
   * same energy in every mode), scaled so that the RMS over x of
   * Σ a_m cos(k_m x + phase_m) is `rms` (it is sqrt(Σ a_m²/2)). With
   * `random_phases` each mode's phase is uniform in [0, 2π) (periodic
   * sides), otherwise 0 (cosines keep the walls' symmetry). Drawn from
   * std::mt19937_64(seed): per mode the coefficient, then the phase, so a
   * seed gives the same interface on every machine.
   */
  InterfaceModes random_interface_modes(unsigned int n, double rms, bool flat, bool random_phases,
                                        unsigned long seed);

  /**
   * The cosine amplitudes a_m = (2/L) ∫ (z − z̄) cos(π m x / L) dx,
   * m = 1..n_modes, of the profile z(x) through the points (x_i, z_i) (in
   * any order; piecewise linear between them, constant beyond the first and
   * last), by the midpoint rule on 4000 points of [0, L]. Empty if there
   * are no points.
   */
  std::vector<double> profile_cosine_modes(const std::vector<double> &x, const std::vector<double> &z,
                                           double length, unsigned int n_modes);
} // namespace granular::analysis

#endif
