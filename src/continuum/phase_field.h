#ifndef granular_continuum_phase_field_h
#define granular_continuum_phase_field_h

// Private to src/continuum: the advected phase field c of a two-phase flow
// (c = 1 heavy, 0 light) on the Stokes problem's triangulation.
//
// Discretisation (docs/theory/two_phase.md has the argument in full):
//  - continuous Q1, the pressure's space. The discrete velocity of the
//    Taylor–Hood pair satisfies ∫ q ∇·u_h = 0 for every Q1 function q, c_h
//    among them, so with u·n = 0 on the walls the Galerkin advection term
//    ∫ 1 · u_h·∇c_h = −∫ c_h ∇·u_h = 0: the volume of each phase is
//    conserved to the solver tolerance, whatever the mesh.
//  - variable-step BDF2 in time (BDF1 on the first step), fully implicit
//    advection with the new velocity, plus an artificial diffusion ν_K per
//    cell from the entropy-viscosity method (Guermond–Pasquetti, as in
//    deal.II step-31 and ASPECT): ν_K = min(β h_K |u|_K, c_R h_K² |R_E|_K /
//    ‖E − Ē‖_∞), E = (c − c_m)²/2, R_E the entropy residual from the two
//    previous states. Diffusion does not change ∫c (∫∇1·∇c = 0).
//  - solved with GMRES + ILU (the mass term dominates at CFL ≤ 1).

#include <granular/continuum/material_model.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <memory>
#include <vector>

namespace granular::continuum
{
  struct PhaseFieldOptions
  {
    double entropy_beta     = 0.052; ///< β of the first-order viscosity ν_max = β h |u| [-]
    double entropy_c_R      = 0.11;  ///< c_R of the entropy viscosity [-]
    double solver_tolerance = 1e-12; ///< GMRES, relative to ‖rhs‖
  };

  /// Volumes and bounds of the phase field (collective).
  struct PhaseMeasures
  {
    double volume_heavy = 0; ///< ∫ c [m^dim]
    double volume_light = 0; ///< ∫ (1 − c)
    double minimum      = 0; ///< min of the nodal values (undershoot if < 0)
    double maximum      = 0; ///< max (overshoot if > 1)
  };

  template <int dim>
  class PhaseField
  {
  public:
    using Vector      = dealii::TrilinosWrappers::MPI::Vector;
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;

    PhaseField(const dealii::parallel::distributed::Triangulation<dim> &triangulation,
               const std::vector<bool>                                  &periodic_axes,
               const PhaseFieldOptions                                 &settings);

    /// Distributes the DoFs on the current mesh, constraints (hanging
    /// nodes, periodicity), matrix; resizes the vectors (contents lost).
    void setup_dofs();
    /// c^n = c^{n−1} = interpolant of c0.
    void interpolate(const std::function<double(const dealii::Point<dim> &)> &c0);

    /// One BDF step from c^n (and c^{n−1}) with the velocity of
    /// `stokes_solution` (ghosted, on stokes_dofs): Δt = dt, previous step
    /// dt_previous (0: BDF1). Returns the GMRES iterations. Throws
    /// NumericalFailure if the solve fails or the field is not finite.
    unsigned int advance(const dealii::DoFHandler<dim> &stokes_dofs,
                         const BlockVector             &stokes_solution,
                         double                         dt,
                         double                         dt_previous);

    /// c* = c^n + ω (c^n − c^{n−1}) into `extrapolated` (ω = 0: c^n): the
    /// phase the flow step uses for t^{n+1}.
    void extrapolate(double omega);

    PhaseMeasures measures() const;

    /// Phase values at the points of one cell (the Stokes problem's cell
    /// iterator on the same triangulation), from `extrapolated`.
    void values_on_cell(const typename dealii::Triangulation<dim>::cell_iterator &cell,
                        const dealii::FEValues<dim>                              &stokes_values,
                        std::vector<double>                                      &values) const;
    /// c at a reference-cell point of a cell, from c^n.
    double value_at(const typename dealii::Triangulation<dim>::cell_iterator &cell,
                    const dealii::Point<dim>                                 &unit_point) const;
    /// max − min of c^n over the vertices of a (locally owned or ghost) cell.
    double variation_on_cell(const typename dealii::Triangulation<dim>::cell_iterator &cell) const;

    const dealii::DoFHandler<dim> &dofs() const { return dof_handler; }
    /// c^n and c^{n−1} (ghosted): the states that refinement must transfer.
    Vector &current() { return current_; }
    Vector &previous() { return previous_; }
    const Vector &current() const { return current_; }
    /// After the vectors were set on a new mesh: apply the constraints
    /// and refresh c*.
    void finish_transfer();
    unsigned long n_dofs() const { return dof_handler.n_dofs(); }

  private:
    /// ν_K per locally owned cell (active index) from c^n, c^{n−1}, u.
    std::vector<double> entropy_viscosity(const dealii::DoFHandler<dim> &stokes_dofs,
                                          const BlockVector             &stokes_solution,
                                          double                         dt_previous) const;

    const dealii::parallel::distributed::Triangulation<dim> &triangulation;
    std::vector<bool>                                        periodic_axes;
    PhaseFieldOptions                                       settings;
    MPI_Comm                                                 comm;
    dealii::FE_Q<dim>                                        fe;
    dealii::DoFHandler<dim>                                  dof_handler;
    dealii::IndexSet                                         owned, relevant;
    dealii::AffineConstraints<double>                        constraints;
    dealii::TrilinosWrappers::SparseMatrix                   matrix;
    Vector current_, previous_, extrapolated_; ///< ghosted
    Vector rhs, solution;                      ///< owned
    mutable std::unique_ptr<dealii::FEValues<dim>> cached_values; ///< for values_on_cell
  };
} // namespace granular::continuum

#endif
