#ifndef granular_stability_layered_system_h
#define granular_stability_layered_system_h

/**
 * @file
 * Growth rates from a direct solution of the linearised interface and wall
 * conditions (thesis Eq. 6A12–6A16), built from the general solution of the
 * linearised Navier–Stokes equations in each medium:
 *   (D² − K²)(D² − m²) w = 0,  m² = K² + φρ n / η,
 * for the vertical velocity w(z) e^{iKx + nt}.
 *
 * Interphase drag: a layer may feel a linear friction −β u per unit bulk
 * volume (the gas resisting the grains' motion through it, linearised
 * about the fluidized base state; fluidization/fluidization_model.h). In
 * the bulk equations ρ n u = −∇p + η∇²u − β u it enters exactly where ρ n
 * does, so the layer's second exponent becomes
 *   m² = K² + (φρ n + β)/η
 * and the pressure of each mode (ρ n + β) instead of ρ n. In the
 * creeping-flow limit the drag stays (m² = K² + β/η) and the residual is
 * still linear in n; an inviscid layer with drag is a Darcy medium, and two
 * of them give the Darcy limit
 *   n = Δw K / (β_H coth K h_H + β_L coth K h_L),
 * which grows with K without bound (n → Δw K/(β_H + β_L) for K h ≫ 1):
 * drag alone selects no wavelength (docs/theory/stability.md).
 *
 * Anisotropic drag (β_x across, β_z along gravity, as the gas going
 * straight up each column gives): the layer's modes are e^{±s₁z}, e^{±s₂z}
 * with s² the roots of η(s² − K²)² − (ρn + β_x)s² + (ρn + β_z)K² = 0,
 * which may be a complex-conjugate pair; the mode pressure has ρn + β_x.
 * The residual is then evaluated in complex arithmetic (real at real n,
 * to rounding). An inviscid anisotropic layer has s = K sqrt(B_z/B_x), and
 * the Darcy limit becomes n = Δw K / Σ sqrt(β_x β_z) coth(s h).
 * The complex residual also serves the Floquet analysis of a vibrated bed
 * (floquet.h), which evaluates it at n = μ + i j ω.
 *
 * - Two semi-infinite media: 2 modes per medium, a 4×4 system — an
 *   independent check of the closed form Eq. 6.8 (closed_form.h).
 * - Two finite layers between walls (no-slip or free-slip each): 4 modes per
 *   layer, an 8×8 system; with inertia, or in the creeping-flow limit
 *   (ρ n → 0, m = K). This is what finite-box continuum simulations are
 *   compared with.
 *
 * Numerics: the modes are written in bounded forms anchored at both ends of
 * each layer (e^{−Ks}, e^{−K(h−s)}) so nothing overflows for K h ≫ 1; the
 * viscous modes are divided differences (e^{−ms} − e^{−Ks})/(m − K) so the
 * basis stays independent as m → K (creeping flow, η → ∞); thin layers
 * (K h < 1) use the entire-function basis cosh, sinh/K and their divided
 * differences, which tends to {1, s, s², s³}. The system is solved with
 * the interface amplitude normalised; the growth rate is the root of the
 * remaining normal-stress condition (equivalent to det = 0 but monotone in
 * n, so it can be bracketed).
 */

#include <granular/stability/two_media.h>

#include <complex>
#include <limits>
#include <optional>

namespace granular::stability
{
  enum class Wall
  {
    no_slip,  ///< u = w = 0
    free_slip ///< w = 0, τ_xz = 0
  };

  struct Layer
  {
    /// [m] thickness; infinity for a semi-infinite medium.
    double thickness = std::numeric_limits<double>::infinity();
    /// Condition at the wall that bounds the layer (ignored if semi-infinite).
    Wall wall = Wall::no_slip;
    /// β [kg/(m^3 s)] ≥ 0: linear drag per unit bulk volume on the layer's
    /// velocity, across gravity (and along it unless vertical_drag is set);
    /// 0 = none.
    double drag = 0.0;
    /// β_z [kg/(m^3 s)] ≥ 0 along gravity, if it differs from `drag`.
    std::optional<double> vertical_drag = std::nullopt;
  };

  enum class Inertia
  {
    included,     ///< full linearised Navier–Stokes
    creeping_flow ///< Stokes limit: ρ n terms dropped, m² = K² + β/η
  };

  struct LayeredProblem
  {
    TwoMedia media;
    Layer    heavy; ///< upper layer (heavy medium H), wall on top
    Layer    light; ///< lower layer (light medium L), wall at the bottom
    Inertia  inertia = Inertia::included;
  };

  /// The Darcy limit: two inviscid layers with drag and no inertia,
  /// n = φΔρ g K / (β_H coth K h_H + β_L coth K h_L) (coth → 1 for a
  /// semi-infinite layer; with anisotropic drag β → sqrt(β_x β_z) and
  /// K h → K sqrt(β_z/β_x) h). InputError unless every drag is > 0.
  double growth_rate_darcy(const LayeredProblem &problem, double K);

  /**
   * Normal-stress residual G(n) = φ(ρ_H−ρ_L) g + n (σ_H − σ_L) at the
   * interface for a unit interface velocity; G(n) = 0 at the growth rate.
   * Decreasing in n, G(0) = φΔρ g > 0.
   */
  double layered_residual(const LayeredProblem &problem, double K, double n);
  /// The same at a complex growth rate n (a Floquet harmonic μ + i j ω).
  std::complex<double> layered_residual(const LayeredProblem &problem, double K, std::complex<double> n);

  /// The growing root n > 0 [1/s]; 0 if the configuration is stable.
  double growth_rate_layered(const LayeredProblem &problem, double K);

  /// Two semi-infinite media with inertia: the four interface conditions
  /// solved directly (the 4×4 system of docs/theory/stability.md).
  double growth_rate_interface_system(const TwoMedia &media, double K);
} // namespace granular::stability

#endif
