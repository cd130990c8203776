#ifndef granular_stability_layer_modes_h
#define granular_stability_layer_modes_h

// Private to the stability module: the basis of solutions of
// (D² − s₁²)(D² − s₂²) w = 0 in one layer, in the layer's own coordinate
// s ≥ 0 pointing away from the interface (s = 0) towards the wall (s = h).
// With isotropic drag s₁ = K (the potential modes) and s₂ = m; with
// anisotropic drag or a complex growth rate (Floquet harmonics) both
// exponents differ from K and may be complex (Scalar = std::complex<double>,
// Re s₁, Re s₂ > 0).

#include <array>
#include <vector>

namespace granular::stability::internal
{
  /// Derivatives d^k w / ds^k, k = 0..3, of one mode at one point.
  template <class Scalar>
  using DerivativesT = std::array<Scalar, 4>;
  using Derivatives  = DerivativesT<double>;

  template <class Scalar>
  struct ModeT
  {
    DerivativesT<Scalar> at_interface{}; ///< at s = 0
    DerivativesT<Scalar> at_wall{};      ///< at s = h (unused for semi-infinite layers)
  };
  using Mode = ModeT<double>;

  /**
   * Modes of a layer of thickness h (infinity: semi-infinite, decaying
   * modes only). `viscous` false: the first pair only (inviscid medium).
   * delta = s₂ − s₁, passed separately because it is computed without
   * cancellation (e.g. (φρn/η)/(m + K)).
   */
  template <class Scalar>
  std::vector<ModeT<Scalar>> layer_modes(Scalar s1, Scalar s2, Scalar delta, double h, bool viscous);
} // namespace granular::stability::internal

#endif
