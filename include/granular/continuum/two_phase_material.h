#ifndef granular_continuum_two_phase_material_h
#define granular_continuum_two_phase_material_h

/**
 * @file
 * The material of a two-phase flow: a heavy medium (phase value c = 1) and
 * a light one (c = 0), each with its own rheology law (any ViscosityLaw:
 * Newtonian, Bingham, Herschel–Bulkley, μ(I) with any regularisation), bulk
 * density φρ_p and gas support fraction s (the part of its weight the
 * fluidising gas carries, fluidization_model.h; s > 1 pushes the medium
 * up). At a point with phase value c
 * (clipped to [0, 1]: the advected field over- and undershoots slightly):
 *
 *   η   = mix(c; η_H, η_L)            viscosity, each law at the same (γ̇_δ, P)
 *   ρ   = mix(c; φρ_H, φρ_L)          inertia
 *   f   = [c (1−s_H)φρ_H + (1−c)(1−s_L)φρ_L] g   body force (the net weight)
 *   β   = c β_H + (1−c) β_L           drag per bulk volume on the velocity,
 *                                     lateral and vertical (along −g) apart
 *   f  += ρ A ω² sin(ω t) e_up       a vibrated container (x_c = A sin ωt
 *                                     along up) in the container's frame:
 *                                     −ρ ẍ_c on the density of the inertia
 *                                     above: the whole mass, not the net
 *                                     weight
 *
 * with the mixing rule a parameter for η and ρ (the net weight mixes
 * arithmetically: it may vanish or change sign): arithmetic c a + (1−c) b, harmonic
 * 1/(c/a + (1−c)/b), geometric a^c b^(1−c). The derivatives of η follow
 * by the chain rule from each law's. Because the body force is the weight
 * less what the gas carries, the solution pressure p is the contact
 * (granular) pressure that sets the yield stress τ_y = μ_s P: the gas
 * pressure never enters the momentum balance of the solids.
 *
 * P = max(p, P_min) and the continuation δ come from LawPoint
 * (material_model.h), as for the single-phase material.
 */

#include <granular/continuum/material_model.h>
#include <granular/rheology/viscosity_law.h>

#include <memory>
#include <string>

namespace granular::continuum
{
  enum class MixingRule
  {
    arithmetic,
    harmonic,
    geometric
  };

  /// "arithmetic", "harmonic", "geometric".
  std::string to_string(MixingRule rule);
  /// Inverse of to_string; throws InputError naming `entry`.
  MixingRule  mixing_rule_from_string(const std::string &name, const std::string &entry);

  /// mix(c; a, b) and its partial derivatives ∂/∂a, ∂/∂b (a, b > 0).
  struct Mixed
  {
    double value = 0, d_a = 0, d_b = 0;
  };
  Mixed mix(MixingRule rule, double c, double a, double b);

  /// One medium of the pair.
  struct Medium
  {
    std::shared_ptr<const rheology::ViscosityLaw> law;
    double bulk_density     = 1500.0; ///< φ ρ_p [kg/m^3]
    double support_fraction = 0.0;    ///< s ≥ 0: share of the weight carried by the gas
    /// β [kg/(m^3 s)] ≥ 0: the gas' linear drag per bulk volume on the
    /// medium's velocity across and along gravity (fluidization_model.h).
    double drag_lateral = 0.0, drag_vertical = 0.0;
    /// For the inertial-number output: d [m] and ρ_p [kg/m^3]; 0 = not granular.
    double grain_diameter   = 0.0;
    double particle_density = 2500.0;
  };

  template <int dim>
  class TwoPhaseMaterial : public MaterialModel<dim>
  {
  public:
    struct Parameters
    {
      Medium                 heavy, light;
      dealii::Tensor<1, dim> gravity;                 ///< g [m/s^2]
      MixingRule             viscosity_mixing = MixingRule::arithmetic;
      MixingRule             density_mixing   = MixingRule::arithmetic;
      double                 minimum_pressure = 1e-6; ///< P_min [Pa]
      /// Vertical vibration of the container, A sin(2π f t) along −g:
      /// amplitude A [m] ≥ 0 (0: none) and frequency f [Hz].
      double                 vibration_amplitude = 0.0, vibration_frequency = 0.0;
    };

    /// Throws InputError if a parameter is out of range.
    explicit TwoPhaseMaterial(const Parameters &parameters);

    /// Needs in.composition (throws NumericalFailure if it is missing:
    /// the problem has no phase field attached).
    void evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const override;

    const Parameters &parameters() const { return prm; }

  private:
    Parameters prm;
  };
} // namespace granular::continuum

#endif
