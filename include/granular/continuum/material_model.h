#ifndef granular_continuum_material_model_h
#define granular_continuum_material_model_h

/**
 * @file
 * What the Stokes assembly asks of the material at its quadrature points
 * (ASPECT's MaterialModelInputs/Outputs, batched per cell). The assembly
 * never sees a rheology law directly: a single-phase μ(I) flow uses
 * ViscosityLawMaterial (viscosity_law_material.h); the two-phase flow uses
 * TwoPhaseMaterial (two_phase_material.h), which reads the phase field
 * (composition) at the same points.
 *
 * Both evaluate their laws through one LawPoint (below): the continuation
 * shear rate δ and the pressure floor P_min are applied there and nowhere
 * else, so every material treats them alike.
 */

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <cmath>
#include <vector>

namespace granular::continuum
{
  /// State at n evaluation points (one cell's quadrature points).
  template <int dim>
  struct MaterialInputs
  {
    explicit MaterialInputs(unsigned int n = 0) { resize(n); }
    void resize(unsigned int n)
    {
      position.resize(n);
      velocity.resize(n);
      strain_rate.resize(n);
      pressure.resize(n);
      composition.clear();
    }
    unsigned int size() const { return position.size(); }

    std::vector<dealii::Point<dim>>                   position;    ///< [m]
    std::vector<dealii::Tensor<1, dim>>               velocity;    ///< [m/s]
    std::vector<dealii::SymmetricTensor<2, dim>>      strain_rate; ///< D = sym ∇u [1/s]
    std::vector<double>                               pressure;    ///< solution pressure [Pa]
    /// Phase (composition) value c at the points, c = 1 in the heavy
    /// (upper) medium and 0 in the light one; empty when the problem has
    /// no phase field (single-phase flows).
    std::vector<double>                               composition;
    /**
     * Continuation shear rate δ [1/s] the nonlinear solver is currently
     * at (step-57-style continuation: wide first, then tightened to the
     * final value). A model evaluates its law at sqrt(|γ̇|² + δ²); δ = 0
     * leaves the law's own regularisation alone.
     */
    double regularization_shear_rate = 0.0;
    /// [s] the time the operator is evaluated at (t^{n+1} in a time step,
    /// 0 for a steady solve): for time-dependent body forces such as the
    /// container-frame force of a vibrated box.
    double time = 0.0;
  };

  /// Material response at the same points.
  template <int dim>
  struct MaterialOutputs
  {
    explicit MaterialOutputs(unsigned int n = 0) { resize(n); }
    void resize(unsigned int n)
    {
      density.assign(n, 0.0);
      viscosity.assign(n, 0.0);
      d_viscosity_d_shear_rate.assign(n, 0.0);
      d_viscosity_d_pressure.assign(n, 0.0);
      body_force.assign(n, dealii::Tensor<1, dim>());
      drag.assign(n, dealii::Tensor<1, dim>());
      inertial_number.assign(n, 0.0);
    }

    std::vector<double> density;                  ///< bulk density φρ_p [kg/m^3]
    std::vector<double> viscosity;                ///< η [Pa s]
    /// ∂η/∂|γ̇| [Pa s^2], |γ̇| = sqrt(2 D:D) the raw (unregularised) rate.
    std::vector<double> d_viscosity_d_shear_rate;
    /// ∂η/∂p [s]; zero where the pressure floor is active.
    std::vector<double> d_viscosity_d_pressure;
    std::vector<dealii::Tensor<1, dim>> body_force; ///< f [N/m^3], e.g. ρ g
    /**
     * β [kg/(m^3 s)] ≥ 0 per component: a linear friction −β_k u_k on the
     * velocity (the gas resisting the grains' motion through it; zero for
     * a dry medium). It does not depend on u, so the Jacobian is exact.
     */
    std::vector<dealii::Tensor<1, dim>> drag;
    /// Diagnostic only (output): I = |γ̇| d / sqrt(P/ρ_p), 0 if not granular.
    std::vector<double> inertial_number;
  };

  /// Pluggable material: batched evaluation, no state of its own.
  template <int dim>
  class MaterialModel
  {
  public:
    virtual ~MaterialModel() = default;
    virtual void evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const = 0;
  };

  /// |γ̇| = sqrt(2 D:D): equals |du/dz| in simple shear u = u(z) e_x.
  template <int dim>
  inline double shear_rate(const dealii::SymmetricTensor<2, dim> &strain_rate)
  {
    return std::sqrt(2.0 * (strain_rate * strain_rate));
  }

  /**
   * Where a material evaluates its rheology law at one point: the rate
   * regularised by the continuation shear rate δ and the pressure floored,
   *
   *   γ̇_δ = sqrt(|γ̇|² + δ²),   P = max(p, P_min).
   *
   * δ = 0 leaves the law's own regularisation alone. Where the floor is
   * active ∂η/∂p must be 0 (the Jacobian of the floored law), and the
   * chain rule through γ̇_δ gives ∂η/∂|γ̇| = ∂η/∂γ̇_δ · |γ̇|/γ̇_δ; the two
   * helpers below apply exactly that, so a negative p (transiently, or at
   * a free surface) never produces a NaN.
   */
  struct LawPoint
  {
    double rate          = 0.0; ///< |γ̇| [1/s], raw
    double rate_law      = 0.0; ///< γ̇_δ [1/s], what the law sees
    double pressure_law  = 0.0; ///< max(p, P_min) [Pa]
    bool   floored       = false;

    template <int dim>
    LawPoint(const dealii::SymmetricTensor<2, dim> &strain_rate, double p, double delta, double minimum_pressure)
      : rate(shear_rate(strain_rate))
      , rate_law(std::sqrt(rate * rate + delta * delta))
      , pressure_law(p > minimum_pressure ? p : minimum_pressure)
      , floored(!(p > minimum_pressure))
    {}

    /// ∂η/∂|γ̇| from the law's ∂η/∂γ̇_δ (0/0 at rate = δ = 0 avoided:
    /// rate_law = 0 only when rate = 0).
    double d_eta_d_rate(double d_eta_d_rate_law) const
    {
      return rate_law > 0 ? d_eta_d_rate_law * rate / rate_law : 0.0;
    }
    /// ∂η/∂p: the law's ∂η/∂P, or 0 where the floor is active.
    double d_eta_d_pressure(double d_eta_d_pressure_law) const
    {
      return floored ? 0.0 : d_eta_d_pressure_law;
    }
  };
} // namespace granular::continuum

#endif
