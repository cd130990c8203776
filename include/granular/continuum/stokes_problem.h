#ifndef granular_continuum_stokes_problem_h
#define granular_continuum_stokes_problem_h

/**
 * @file
 * Incompressible Stokes flow with a viscosity η(|γ̇|, P) supplied per
 * quadrature point by a MaterialModel:
 *
 *   −∇·(2η D(u)) + ∇p = f,   ∇·u = 0,
 *
 * Taylor–Hood Q2/Q1 on a parallel::distributed::Triangulation, Trilinos
 * block matrices, FGMRES with a block upper-triangular preconditioner (one
 * AMG V-cycle on the velocity block; the 1/η-weighted pressure mass matrix
 * for the Schur complement), as in deal.II step-32/55. Nonlinear solve:
 * Picard, or Newton with backtracking using the law's derivatives, inside a
 * continuation in the regularization shear rate (step-57). Constraints are
 * hanging nodes + periodicity + Dirichlet, so refinement can be added later.
 *
 * Phases in the deal.II tutorial order: setup_system(), solve() (assembly
 * and the linear solver live inside), output_results(); run() does all.
 * The deal.II objects live in a private Data struct (src/continuum), which
 * keeps this header light for scenes and tests.
 */

#include <granular/continuum/boundary_conditions.h>
#include <granular/continuum/box_geometry.h>
#include <granular/continuum/material_model.h>
#include <granular/continuum/stokes_parameters.h>
#include <granular/io/csv.h>

#include <mpi.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace granular::continuum
{
  /// One continuation stage (or the initial reference-viscosity solve).
  struct NonlinearStage
  {
    double       regularization_shear_rate = 0.0; ///< δ [1/s]
    unsigned int nonlinear_iterations      = 0;
    unsigned int linear_iterations         = 0;   ///< FGMRES, summed
    unsigned int picard_fallbacks          = 0;   ///< failed line searches
    double       initial_residual          = 0.0;
    double       final_residual            = 0.0;
    bool         converged                 = false;
  };

  struct SolveReport
  {
    std::vector<NonlinearStage> stages;
    unsigned int nonlinear_iterations = 0; ///< all stages
    unsigned int linear_iterations    = 0; ///< all stages and the initial solve
    double       reference_residual   = 0.0; ///< ‖R‖ of the initial guess
    double       final_residual       = 0.0;
    double       wall_time            = 0.0; ///< [s]
    unsigned long n_dofs              = 0;
    /// Velocity AMG hierarchies built: one per linear solve, fewer with
    /// StokesParameters::reuse_velocity_amg.
    unsigned int velocity_amg_builds = 0;
  };

  /// L2 norm and sampled maximum of the velocity error.
  struct ErrorNorms
  {
    double l2  = 0.0; ///< (∫|u_h − u|²)^{1/2} [m^{(dim+2)/2}/s]
    double max = 0.0; ///< max |u_h − u| over 6^dim equispaced points per cell [m/s]
  };

  template <int dim>
  class StokesProblem
  {
  public:
    using VelocityFunction = std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)>;

    /// Throws InputError for an invalid geometry, boundary set or setting.
    StokesProblem(MPI_Comm                                 comm,
                  const BoxGeometry                       &geometry,
                  const BoundaryConditions                &boundary_conditions,
                  std::shared_ptr<const MaterialModel<dim>> material,
                  const StokesParameters                    &settings);
    ~StokesProblem();

    /// setup_system() then solve(). Throws NumericalFailure if a stage
    /// does not converge (message: stage, iterations, residuals).
    SolveReport run();

    void        setup_system();
    /// Refines once every cell whose centre satisfies `flag` (p4est keeps
    /// the 2:1 balance) and redistributes the DoFs; hanging nodes become
    /// constraints. The current solution is transferred to the new mesh
    /// (parallel::distributed::SolutionTransfer, then the constraints
    /// applied), so a solved or time-stepped state survives refinement.
    void        refine_where(const std::function<bool(const dealii::Point<dim> &)> &flag);
    SolveReport solve();

    /// Writes <base>_<cycle, 4 digits>.pvtu (+ one .vtu per rank) and <base>.pvd in dir:
    /// velocity, pressure, viscosity, inertial number, strain rate. The
    /// .pvd (io/pvd.h) lists frames 0..cycle at their physical `time` [s];
    /// a steady study (time < 0) lists them by cycle. A run resumed in the
    /// same dir continues the series it finds there.
    void output_results(const std::filesystem::path &dir,
                        const std::string           &base,
                        unsigned int                 cycle = 0,
                        double                       time  = -1.0) const;

    /// The same velocity and pressure as one HDF5 file written collectively
    /// by all ranks, <base>_<cycle, 4 digits>.h5 (datasets nodes, cells,
    /// velocity, pressure; duplicate vertices merged), and its XDMF
    /// description <base>_<cycle>.xdmf for ParaView/VisIt (stokes_hdf5_output.cc).
    void output_hdf5(const std::filesystem::path &dir, const std::string &base, unsigned int cycle = 0) const;

    /// Fields sampled at n equispaced points on the segment a→b (columns
    /// s_m, x_m, y_m[, z_m], u_x_m_per_s, ..., p_Pa, viscosity_Pa_s,
    /// shear_rate_per_s, inertial_number). Collective; same on all ranks.
    io::Table line_profile(const dealii::Point<dim> &a,
                           const dealii::Point<dim> &b,
                           unsigned int              n_points) const;

    /// Velocity error against an exact solution. Collective.
    ErrorNorms velocity_error(const VelocityFunction &exact) const;

    /// The last report of solve().
    const SolveReport &report() const { return last_report; }
    unsigned long      n_dofs() const;
    /// The smallest cell edge [m] (the h of convergence tables).
    double             min_cell_size() const;

  private:
    // The time stepper (time_stepper.h) drives the assembly's transient
    // terms and the per-step nonlinear solve through the private Data.
    template <int>
    friend class TimeStepper;
    template <int>
    friend class TwoPhaseFlow; // attaches the phase field, adapts the mesh

    struct Data;
    std::unique_ptr<Data> d;
    SolveReport           last_report;
  };
} // namespace granular::continuum

#endif
