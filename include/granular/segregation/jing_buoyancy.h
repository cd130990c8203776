#ifndef granular_segregation_jing_buoyancy_h
#define granular_segregation_jing_buoyancy_h

/**
 * @file
 * Jing et al. (2020)'s empirical Archimedean-type lift on an intruder in a
 * plane shear flow, as the thesis quotes it for comparison (Eq. 5.7):
 *   F_b = f(D) φ ρ_p g V_I,  f(D) = (1 − c_1 e^{−D/a_1})(1 + c_2 e^{−D/a_2}),
 * D = d_I/d_p. f → 1 for D ≫ 1 (classic Archimedes); at D = 1 with
 * φ = 0.55, f φ ≈ 1 (a bed particle floats). The thesis finds it
 * over-predicts its chute's lift for D < 6 (Fig. 5.7): the fit was made
 * for a linear shear profile, not a Bagnold one.
 */

#include <granular/segregation/bed.h>

namespace granular::segregation
{
  struct JingFit
  {
    double c1 = 1.43; ///< [-]
    double c2 = 3.55; ///< [-]
    double a1 = 0.92; ///< [-], > 0
    double a2 = 2.94; ///< [-], > 0
  };

  /// f(D) [-] for D = d_I/d_p > 0.
  double jing_size_factor(double size_ratio, const JingFit &fit = {});

  /// F_b = f(d_I/d_p) φ ρ_p g V_I [N].
  double jing_lift(const Bed &bed, const Intruder &intruder, const JingFit &fit = {});
} // namespace granular::segregation

#endif
