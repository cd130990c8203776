#ifndef granular_stability_floquet_h
#define granular_stability_floquet_h

/**
 * @file
 * The growth of an interface mode in a vibrated container: the Floquet
 * exponent of the linearised two-layer system (layered_system.h) whose
 * driving weight is modulated by the container's vertical vibration
 * x_c = A sin(ω t). In the container's frame every medium feels −ρ ẍ_c on
 * its whole bulk density, so the net-weight contrast that drives the mode
 * becomes
 *
 *   Δw(t) = Δw₀ − c sin(ω t),   c = φ(ρ_H − ρ_L) A ω²,
 *
 * while the gas, which carries a share of the weights (g_eff), does not
 * shake with the box. The vibration acts on the whole density contrast and
 * g_eff only on the net weights: with the gas carrying ~98 % of the weight,
 * c is tens of times Δw₀.
 *
 * Hill's method: the mode is ζ(t) = e^{μt} Σ_j ζ_j e^{i j ω t}. Each
 * harmonic s_j = μ + i j ω sees the layers' own response (the complex
 * layered residual G(s_j), viscosity, drag and inertia exact), and the
 * modulation couples neighbours through the interface's normal-stress
 * balance:
 *
 *   G(s_j) ζ_j − c/(2i) ζ_{j−1} + c/(2i) ζ_{j+1} = 0,   |j| ≤ J.
 *
 * The exponent μ is the largest real root of the determinant (real for
 * real μ: the system is its own complex conjugate with j → −j). The
 * subharmonic branch s_j = μ + i (j + ½) ω is searched as well; the larger
 * exponent is returned. In creeping flow the rate responds at once to
 * Δw(t), whose modulation averages out: μ is the unvibrated rate exactly.
 */

#include <granular/stability/layered_system.h>

namespace granular::stability
{
  struct Vibration
  {
    double amplitude = 0.0; ///< A [m] ≥ 0
    double frequency = 0.0; ///< f [Hz] > 0 when A > 0
  };

  struct FloquetResult
  {
    double       exponent    = 0.0;   ///< μ [1/s]; 0 if the mode does not grow
    double       unvibrated  = 0.0;   ///< growth_rate_layered without the vibration [1/s]
    bool         subharmonic = false; ///< the growing solution has period 2/f
    unsigned int harmonics   = 0;     ///< J used
  };

  /**
   * Floquet exponent of mode K [1/m] of `problem` under `vibration`, with
   * harmonics |j| ≤ J (12 gives 1e-8 for the thesis' bed, tests/stability/
   * floquet.cc); exponents below 1e-4 of the bound are reported as 0. InputError for a negative amplitude, a non-positive
   * frequency with A > 0, or J = 0; NumericalFailure if the search fails.
   */
  FloquetResult floquet_exponent(const LayeredProblem &problem, double K, const Vibration &vibration,
                                 unsigned int harmonics = 12);
} // namespace granular::stability

#endif
