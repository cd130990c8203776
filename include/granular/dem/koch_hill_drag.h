#ifndef granular_dem_koch_hill_drag_h
#define granular_dem_koch_hill_drag_h

/**
 * @file
 * Gas drag on a particle in a dense bed, Koch–Hill correlation (Hill, Koch
 * & Ladd 2001; Benyahia et al. 2006; thesis Eq. 2.20–2.24), for a
 * prescribed gas flow: the hook by which a fluidized DEM bed feels the gas.
 *
 *   F_i = (V_i / φ) β (u_f − u_i),
 *   β   = 18 μ_f ε² φ / d² (F0(φ) + ½ F3(φ) Re),   Re = ε ρ_f |u_f − u_i| d / μ_f,
 *
 * φ the solid and ε = 1 − φ the gas fraction, u_f the interstitial gas
 * velocity (superficial U / ε). So F_i = V_i 18 μ_f ε² / d² (F0 + ½ F3 Re)
 * (u_f − u_i), which for φ → 0, Re → 0 is Stokes' 3π μ_f d (u_f − u_i).
 *
 *   F0 = (1 + 3 sqrt(φ/2) + (135/64) φ ln φ + 16.14 φ)
 *        / (1 + 0.681 φ − 8.48 φ² + 8.16 φ³)          for φ < 0.4,
 *   F0 = 10 φ / ε³                                    for φ ≥ 0.4,
 *   F3 = 0.0673 + 0.212 φ + 0.0232 / ε⁵.
 *
 * Two departures from the thesis' text, both to the published correlation
 * (Benyahia et al. 2006, Eq. 9–11; the form CFDEM's KochHill model uses):
 * the thesis writes F3's last term 0.232/ε², and Eq. 2.20 with (u_i − u_f),
 * which is the sign of the reaction on the gas; the force on the particle
 * opposes its slip. docs/theory/dem.md §"Gas drag" has the numbers.
 */

#include <granular/dem/contact_geometry.h>
#include <granular/fluidization/koch_hill.h>

#include <functional>

namespace granular::dem
{
  struct ParticleSet;

  // The correlation itself lives in the fluidization module, shared with
  // the continuum's gas support; these names keep the DEM spelling.
  using fluidization::GasProperties;
  using fluidization::koch_hill_f0;
  using fluidization::koch_hill_f3;
  using fluidization::minimum_fluidization_velocity;

  /// Drag force [N] on a sphere of diameter d [m] moving at u_p in gas of
  /// interstitial velocity u_f, in a bed of solid fraction φ.
  Vector3 koch_hill_drag(double diameter, const Vector3 &particle_velocity, const Vector3 &gas_velocity,
                         double solid_fraction, const GasProperties &gas);

  /// Uniform upward gas flow through a bed of prescribed solid fraction.
  struct UniformGasFlow
  {
    GasProperties gas;
    Vector3       superficial_velocity = Vector3(0.0, 0.0, 0.0); ///< U [m/s] (volume flux per area)
    double        solid_fraction       = 0.6;                       ///< φ of the bed the gas crosses
  };

  /// The drag of `flow` as a DemSystem external force (set_external_force).
  std::function<Vector3(const ParticleSet &, std::size_t, double)> make_koch_hill_drag(const UniformGasFlow &flow);
} // namespace granular::dem

#endif
