#ifndef granular_calibration_chute_profile_h
#define granular_calibration_chute_profile_h

/**
 * @file
 * The bulk of a steady DEM chute from its time-averaged coarse-grained
 * z-profiles (docs/theory/dem.md §11): the profile columns, the bulk solid
 * fraction φ_b with the free surface h where φ falls to φ_b/2, and the bulk
 * friction, inertial number and hydrostatic check between a margin above
 * the base and below the surface. The Bagnold fit of u_x(z) is
 * bagnold_fit.h's.
 */

#include <granular/cg/coarse_grainer.h>
#include <granular/cg/time_average.h>
#include <granular/dem/particles.h>
#include <granular/rheology/mu_of_i.h>

#include <vector>

namespace granular::calibration
{
  /**
   * The Gaussian z-profile a chute is averaged on: w = `width`, velocity
   * gradient on, points every d/4 from half a diameter below the base to
   * 3 d above the highest moving particle.
   */
  cg::CoarseGrainer chute_profile_grainer(const dem::ParticleSet &particles, double z_base, double diameter,
                                          double width);

  /// The averaged columns at the profile's points, stresses compressive
  /// positive.
  struct ChuteProfile
  {
    std::vector<double> z;              ///< [m]
    std::vector<double> solid_fraction; ///< [-] φ
    std::vector<double> velocity;       ///< [m/s] u_x
    std::vector<double> normal_stress;  ///< [Pa] σ_zz
    /// [Pa] τ = −σ_xz, first index the force: the x-momentum balance is
    /// ∂_z σ_xz = ρ g sin θ, so τ is not the symmetric part.
    std::vector<double> shear_stress;
    std::vector<double> pressure;       ///< [Pa] P = tr σ/3
    std::vector<double> shear_rate;     ///< [1/s] ∂u_x/∂z
  };
  ChuteProfile chute_profile(const cg::CoarseGrainer &grainer, const cg::TimeAverage &average);

  /// Height where φ, coming down from above, first reaches `level` (linear
  /// interpolation); the top of the profile if it never does.
  double crossing_from_above(const std::vector<double> &z, const std::vector<double> &phi, double level);

  /// The free surface and bulk solid fraction of a chute profile.
  struct ChuteSurface
  {
    double height         = 0.0; ///< [m] h
    double solid_fraction = 0.0; ///< [-] φ_b
    /// false: no profile point between the margins (height and
    /// solid_fraction then are those of the last iteration reached).
    bool found = false;
  };

  /**
   * φ_b, the mean φ over [z_base + margin, h − margin], and h, where φ
   * falls to φ_b/2, iterated four times from the guess
   * (`height`, `solid_fraction`), e.g. the nominal depth and φ_0.
   */
  ChuteSurface chute_free_surface(const ChuteProfile &profile, double z_base, double margin, double height,
                                  double solid_fraction);

  /// Means over the bulk [z_base + margin, h − margin].
  struct ChuteBulk
  {
    double friction_normal   = 0.0; ///< [-] τ/σ_zz (= tan θ in steady uniform flow)
    double friction_pressure = 0.0; ///< [-] τ/P
    double inertial_number   = 0.0; ///< [-] local I = |γ̇| d / sqrt(P/ρ_p)
    double friction_residual = 0.0; ///< [-] τ/P − μ(I) of `law`
    /// [-] max |σ_zz − ρ_p φ_b g cos θ (h − z)| / (ρ_p φ_b g cos θ (h − z))
    double hydrostatic_error = 0.0;
  };

  /// θ in radians; `gravity` |g| [m/s²].
  ChuteBulk chute_bulk(const ChuteProfile &profile, const ChuteSurface &surface, double z_base, double margin,
                       double diameter, double density, double gravity, double inclination,
                       const rheology::MuOfIParameters &law);
} // namespace granular::calibration

#endif
