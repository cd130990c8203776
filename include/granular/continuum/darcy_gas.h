#ifndef granular_continuum_darcy_gas_h
#define granular_continuum_darcy_gas_h

/**
 * @file
 * The fluidizing gas as a Darcy flow through the two-phase bed (`Gas flow =
 * darcy`): the gas may cross between columns and channel through the more
 * permeable medium as the interface deforms, as in the DEM's mean-field gas.
 *
 * Per bulk volume the gas' momentum balance without inertia,
 * ε ∇p = −f_d + ε ρ_f g, with the drag f_d = β (u_f − u_s), is the flux of
 * gas relative to the grains
 *
 *   q = ε (u_f − u_s) = −k ∇p',   p' = p + ρ_f g z,   k = 1/r,
 *   r = c r_H + (1 − c) r_L,      r_i = φ_i (a_i + b_i w_i) / ε_i²,   w_i = |q| / ε_i,
 *
 * with Koch–Hill's (a, b) of each medium's grains (the drag per particle
 * volume (a + b w) w at the interstitial slip w) and c the phase field. The
 * grains are incompressible (∇·u_s = 0) and the gas volume balance of the
 * mixture then reads ∇·q = 0:
 *
 *   ∇·(k ∇p') = 0,   −k ∂p'/∂n = −U on the floor (U enters), p = 0 on the
 *   top, no flux through side walls (or periodic).
 *
 * Because q does not depend on u_s, a solenoidal motion of the grains
 * carries the gas with it and feels no drag of its own: what moves the
 * grains is the change of k as the interface moves. The force the gas puts
 * on the grains per bulk volume (drag plus −φ ∇p) is
 *
 *   f_gas = −∇p + ε ρ_f g = −∇p' + φ ρ_f g e_up,
 *
 * which on a laterally uniform bed is the weight the column model carries
 * (U r_i + φ_i ρ_f g per medium).
 *
 * Discretisation: Q1 for p' on the flow's mesh, the resistance r averaged
 * over each cell (so a cell's gas behaves as one Darcy element, as the
 * DEM's gas cells do, and a laterally uniform bed is solved exactly);
 * |q| from the last iterate (Picard, started at |q| = U); CG with AMG.
 * At a point inside a cell the force is Darcy's law with the cell's flux,
 * −∇p' = r(c) q_cell: it follows the phase within the cell as the column
 * gas' force does, where the raw −∇p' would be constant per cell and jump
 * between cells, a force the flow's pressure cannot balance (spurious
 * currents of ~mm/s in the interface band).
 */

#include <deal.II/base/tensor.h>

#include <functional>
#include <memory>
#include <vector>

namespace dealii
{
  class ParameterHandler;
  template <int dim, int spacedim>
  class Triangulation;
  template <int dim, int spacedim>
  class FEValues;
  namespace parallel::distributed
  {
    template <int dim, int spacedim>
    class Triangulation;
  }
} // namespace dealii

namespace granular::continuum
{
  /// One medium's grains as the gas sees them.
  struct DarcyGasMedium
  {
    double solid_fraction = 0.6; ///< φ
    double drag_a = 0.0;         ///< a [kg/(m^3 s)] of the drag per particle volume (a + b w) w
    double drag_b = 0.0;         ///< b [kg/m^4]
  };

  struct DarcyGasParameters
  {
    DarcyGasMedium heavy, light;
    double         superficial_velocity = 1.13; ///< U [m/s]
    double         gas_density          = 1.2;  ///< ρ_f [kg/m^3]
    double         gravity              = 9.81; ///< g [m/s^2], along −e_{dim−1}
    double         tolerance            = 1e-9; ///< relative change of p' that ends the Picard iteration
    unsigned int   max_iterations       = 50;

    /// Subsection "Gas solver": the Picard iteration's Tolerance and
    /// Maximum iterations (the media and the gas come from the scene).
    static void declare_solver_parameters(dealii::ParameterHandler &prm);
    void        parse_solver_parameters(dealii::ParameterHandler &prm);
  };

  template <int dim>
  class DarcyGas
  {
  public:
    using CellIterator = typename dealii::Triangulation<dim, dim>::cell_iterator;
    /// c at the points of `values` on `cell` (the phase field's values_on_cell).
    using CompositionAt =
      std::function<void(const CellIterator &, const dealii::FEValues<dim, dim> &, std::vector<double> &)>;

    /// `periodic[k]`: faces 2k and 2k+1 are periodic (already known to the triangulation).
    DarcyGas(const dealii::parallel::distributed::Triangulation<dim, dim> &tria, const std::vector<bool> &periodic,
             const DarcyGasParameters &parameters);
    ~DarcyGas();

    /// Solves for p' with the phase `c`, on the current mesh (re-sets the
    /// DoFs if the mesh changed). Returns the Picard iterations; throws
    /// NumericalFailure if CG or the iteration does not converge.
    unsigned int solve(const CompositionAt &c);

    /// f_gas = r(c) q_cell + φ ρ_f g e_up at the points of `values` (any FE on
    /// the same mesh) on `cell`; `c` as in solve().
    void force_on_cell(const CellIterator &cell, const dealii::FEValues<dim, dim> &values,
                       const CompositionAt &c, std::vector<dealii::Tensor<1, dim>> &out) const;

    /// Mean gas pressure on the floor [Pa] (p = 0 at the top): the pressure drop over the bed.
    double floor_pressure() const;
    /// max |q_x| / U over the cells' centres: 0 for a laterally uniform bed.
    double maximum_lateral_flux_ratio() const;
    /// Σ of q·n over the top [m^2/s in 2D, m^3/s in 3D]: U × floor area by conservation.
    double outflow() const;

  private:
    struct Data;
    std::unique_ptr<Data> d;
  };
} // namespace granular::continuum

#endif
