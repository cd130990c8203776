#ifndef granular_continuum_stokes_data_h
#define granular_continuum_stokes_data_h

// Private to src/continuum: the deal.II state behind StokesProblem<dim>.
// Kept out of the public header so scenes and tests do not compile the
// Trilinos and p4est headers. Each member function is defined in the .cc of
// its phase (setup, assembly, linear solver, output).

#include <granular/continuum/stokes_problem.h>
#include <granular/io/pvd.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/numerics/data_component_interpretation.h>
#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_precondition.h>

#include <functional>
#include <map>
#include <memory>

namespace granular::continuum
{
  /// Which operator the assembly builds.
  enum class AssemblyMode
  {
    reference, ///< η ≡ reference viscosity (initial guess), no derivatives
    picard,    ///< η from the material, frozen
    newton     ///< η plus its derivatives: the exact Jacobian
  };

  /**
   * The time-dependent terms a time stepper adds to the spatial operator
   * (the assembly stays one function; a steady solve leaves this off):
   *
   *   R_u(v) += ∫ ρ (a u − b)·v  +  [inertia] ∫ ρ ((u·∇)u)·v,
   *
   * with ρ the material density at the quadrature point, a = α/Δt [1/s] the
   * mass coefficient of the BDF formula and b [m/s^2] the velocity history
   * (Σ β_k u^{n−k})/Δt, evaluated from `history` (a ghosted solution-type
   * vector; only its velocity is read). The convective term is linearised
   * about the current iterate: Newton adds (w·∇)u + (u·∇)w, Picard (Oseen)
   * only (u·∇)w, for the increment w. The Schur preconditioner then gets
   * the Cahouet–Chabard part L_p(1/(ρ a + β))⁻¹ next to the 1/η mass
   * matrix (β the material's drag, if any), so it stays good when
   * (ρ a + β) h²/η ≫ 1 (stokes_linear_solver.cc).
   */
  template <class BlockVector>
  struct TransientTerms
  {
    bool               active           = false;
    double             mass_coefficient = 0.0;     ///< a = α/Δt [1/s]
    const BlockVector *history          = nullptr; ///< b [m/s^2], ghosted
    bool               inertia          = false;   ///< the (u·∇)u term
  };

  template <int dim>
  struct StokesProblem<dim>::Data
  {
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;

    Data(MPI_Comm                                  comm,
         const BoxGeometry                        &geometry,
         const BoundaryConditions                 &bcs,
         std::shared_ptr<const MaterialModel<dim>> material,
         const StokesParameters                     &settings);

    // setup (stokes_setup.cc)
    /// Coarse mesh and periodicity; then the global refinement unless
    /// `refine` is false (a checkpoint load restores the refinement).
    void make_grid(bool refine = true);
    void setup_dofs();
    void make_constraints(dealii::AffineConstraints<double> &constraints, bool homogeneous) const;
    /// Subtract the mean pressure when no boundary fixes it.
    void normalise_pressure(BlockVector &owned) const;

    /// "velocity" (a vector) and "pressure": the DataOut names of the
    /// solution's components, one set for every output format.
    static std::vector<std::string> solution_names();
    static std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> solution_kinds();

    // assembly (stokes_assembly.cc): rhs = −R(solution); the matrix only
    // if assemble_matrix. Returns ‖R‖ (constrained rows excluded).
    double assemble(AssemblyMode mode, bool assemble_matrix);
    /// Fills `in` from the current solution on one cell's FEValues points.
    void evaluate_material(const dealii::FEValues<dim> &fe_values,
                           MaterialInputs<dim>         &in,
                           MaterialOutputs<dim>        &out) const;

    // nonlinear solve of one time step (stokes_nonlinear.cc): from the
    // current solution, at the final continuation value only, to
    // ‖R‖ ≤ nonlinear_tolerance · r_ref. If reference_first, one linear
    // solve with η ≡ reference viscosity precedes it (the first step from
    // rest, where the solution has no pressure yet). Does not throw when
    // the iteration fails to converge (the caller decides); a failed
    // linear solve or a non-finite residual throws NumericalFailure.
    SolveReport solve_from_current(double r_ref, bool reference_first);

    // linear solver (stokes_linear_solver.cc): system_matrix · update =
    // system_rhs to ‖r‖ ≤ tolerance. Returns FGMRES iterations.
    unsigned int solve_linear(double tolerance);
    /// Drops the kept velocity AMG (settings.reuse_velocity_amg): the next
    /// linear solve builds a fresh one. Called at the start of every
    /// nonlinear solve and wherever the matrix's sparsity changes.
    void forget_velocity_amg();

    MPI_Comm                                  comm;
    BoxGeometry                               geometry;
    BoundaryConditions                        bcs;
    std::shared_ptr<const MaterialModel<dim>> material;
    StokesParameters                            settings;
    dealii::ConditionalOStream                pcout;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    dealii::FESystem<dim>                             fe;
    dealii::DoFHandler<dim>                           dof_handler;

    std::vector<dealii::IndexSet>     owned_partitioning;
    std::vector<dealii::IndexSet>     relevant_partitioning;
    dealii::IndexSet                  locally_relevant_dofs;
    dealii::AffineConstraints<double> nonzero_constraints; ///< BC values
    dealii::AffineConstraints<double> zero_constraints;    ///< for updates

    dealii::TrilinosWrappers::BlockSparseMatrix system_matrix;
    dealii::TrilinosWrappers::BlockSparseMatrix preconditioner_matrix; ///< (1,1): M_p/η
    /// (1,1): the pressure Laplacian ∫ 1/(ρ a + β) ∇q·∇p (+ a tiny mass
    /// shift), the Cahouet–Chabard part of the Schur preconditioner; used
    /// only where the velocity block has a mass-like part, transient terms
    /// or drag (stokes_linear_solver.cc).
    dealii::TrilinosWrappers::BlockSparseMatrix schur_laplacian;
    bool schur_laplacian_assembled = false;
    /// The velocity block's AMG (and the Cahouet–Chabard Laplacian's) kept
    /// between the Newton iterations of one solve (settings.reuse_velocity_amg),
    /// the FGMRES iterations of its first use, and how many velocity
    /// hierarchies were built.
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> velocity_amg;
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> schur_laplacian_amg;
    unsigned int velocity_amg_fresh_iterations = 0;
    unsigned int velocity_amg_builds           = 0;
    BlockVector solution;     ///< ghosted, satisfies nonzero_constraints
    BlockVector system_rhs;   ///< owned
    BlockVector update;       ///< owned

    bool   pressure_fixed_by_boundary = false; ///< a traction-free face exists
    /// ≥ 0: a closed box's pressure level is set so that the mean of p
    /// over this boundary is 0 (the two-phase flow's lid: the contact
    /// pressure vanishes at the top of the bed); −1: zero domain mean.
    int    pressure_reference_boundary = -1;
    double regularization_shear_rate  = 0.0;   ///< current continuation δ
    double operator_time              = 0.0;   ///< [s] MaterialInputs::time of the next assembly
    TransientTerms<BlockVector> transient;     ///< off for a steady solve
    /// output_results' .pvd series, by file (stokes_output.cc).
    mutable std::map<std::string, io::PvdCollection> pvd_series;
    /// The phase (composition) at a cell's points, for a two-phase flow
    /// (two_phase_flow.cc attaches it); empty for a single-phase flow.
    std::function<void(const typename dealii::Triangulation<dim>::cell_iterator &,
                       const dealii::FEValues<dim> &, std::vector<double> &)>
      composition_at;
    /// A body force from outside the material, added to its f at the same
    /// points: the Darcy gas of a two-phase flow (darcy_gas.h); empty if none.
    std::function<void(const typename dealii::Triangulation<dim>::cell_iterator &,
                       const dealii::FEValues<dim> &, std::vector<dealii::Tensor<1, dim>> &)>
      extra_body_force_at;
  };
} // namespace granular::continuum

#endif
