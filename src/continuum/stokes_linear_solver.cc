// StokesProblem: the linear solve of one nonlinear step. FGMRES on the
// block system [A B1; B 0] with the upper block-triangular preconditioner
//
//   P⁻¹ = [A B1; 0 −S]⁻¹,  S ≈ M_p(1/η)  (the viscosity-weighted pressure
//   mass matrix is spectrally equivalent to B A⁻¹ Bᵀ for variable η),
//
// applied inexactly: one AMG V-cycle for A⁻¹ and a short Jacobi-CG for
// S⁻¹ (step-32's choice). FGMRES, not GMRES, because the inner CG makes
// the preconditioner vary from one application to the next. B1 is the
// Newton (0,1) block, which contains the ∂η/∂p term and differs from Bᵀ.
//
// With the transient terms the velocity block is ρ a M + A(η), whose Schur
// complement behaves like M_p(1/η) for slow (viscous) and like
// L_p(1/ρ)/a for fast (inertial) steps. The Cahouet–Chabard approximation
// adds both inverses,
//
//   S⁻¹ ≈ M_p(1/η)⁻¹ + a L_p(1/ρ)⁻¹,   L_p(1/ρ) = ∫ (1/ρ) ∇q·∇p,
//
// the second applied by one AMG V-cycle; it keeps the FGMRES count flat
// as ρ a h²/η grows (docs/theory/two_phase.md has the measured counts).
#include "stokes_data.h"

#include <granular/core/errors.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>

#include <algorithm>
#include <memory>
#include <sstream>

namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    class BlockTriangularPreconditioner : public Subscriptor
    {
    public:
      using Vector      = TrilinosWrappers::MPI::Vector;
      using BlockVector = TrilinosWrappers::MPI::BlockVector;

      BlockTriangularPreconditioner(const TrilinosWrappers::BlockSparseMatrix &system,
                                    const TrilinosWrappers::SparseMatrix      &schur_mass,
                                    const TrilinosWrappers::PreconditionAMG   &amg,
                                    const TrilinosWrappers::PreconditionJacobi &jacobi,
                                    const TrilinosWrappers::PreconditionAMG   *laplacian_amg = nullptr)
        : system(system), schur_mass(schur_mass), amg(amg), jacobi(jacobi), laplacian_amg(laplacian_amg)
      {}

      void vmult(BlockVector &dst, const BlockVector &src) const
      {
        // Pressure: dst_p = −S⁻¹ src_p, to 1e-2 relative (inexact on purpose).
        {
          SolverControl    control(200, 1e-2 * src.block(1).l2_norm() + 1e-300);
          SolverCG<Vector> cg(control);
          dst.block(1) = 0;
          cg.solve(schur_mass, dst.block(1), src.block(1), jacobi);
          if (laplacian_amg)
            {
              // Cahouet–Chabard: + L_p(1/(ρ a + β))⁻¹ src_p, one V-cycle
              // (the weight carries the mass coefficient a and the drag β).
              Vector inertial(src.block(1));
              laplacian_amg->vmult(inertial, src.block(1));
              dst.block(1) += inertial;
            }
          dst.block(1) *= -1.0;
        }
        // Velocity: dst_u = A⁻¹ (src_u − B1 dst_p).
        Vector rhs(src.block(0));
        Vector tmp(src.block(0));
        system.block(0, 1).vmult(tmp, dst.block(1));
        rhs -= tmp;
        amg.vmult(dst.block(0), rhs);
      }

    private:
      const TrilinosWrappers::BlockSparseMatrix  &system;
      const TrilinosWrappers::SparseMatrix       &schur_mass;
      const TrilinosWrappers::PreconditionAMG    &amg;
      const TrilinosWrappers::PreconditionJacobi &jacobi;
      const TrilinosWrappers::PreconditionAMG    *laplacian_amg;
    };
  } // namespace

  template <int dim>
  void StokesProblem<dim>::Data::forget_velocity_amg()
  {
    velocity_amg.reset();
    schur_laplacian_amg.reset();
    velocity_amg_fresh_iterations = 0;
  }

  template <int dim>
  unsigned int StokesProblem<dim>::Data::solve_linear(double tolerance)
  {
    // The velocity block's AMG: built here, or the one an earlier Newton
    // iteration of this solve built (settings.reuse_velocity_amg). A stale
    // hierarchy is still a valid preconditioner for FGMRES, only a weaker one.
    const bool fresh = !velocity_amg;
    if (fresh)
      {
        const FEValuesExtractors::Vector velocities(0);
        TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
        // The velocity block is a vector Laplacian with Q2 elements: tell ML
        // about the rigid translations and the higher-order shape functions.
        std::vector<std::vector<bool>> constant_modes;
        DoFTools::extract_constant_modes(dof_handler, fe.component_mask(velocities), constant_modes);
        amg_data.constant_modes        = constant_modes;
        amg_data.elliptic              = true;
        amg_data.higher_order_elements = true;
        amg_data.smoother_sweeps       = 2;
        amg_data.aggregation_threshold = 0.02;
        velocity_amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
        velocity_amg->initialize(settings.picard_velocity_preconditioner ? preconditioner_matrix.block(0, 0) :
                                                                           system_matrix.block(0, 0),
                                 amg_data);
        ++velocity_amg_builds;
      }
    const TrilinosWrappers::PreconditionAMG &amg = *velocity_amg;
    TrilinosWrappers::PreconditionJacobi jacobi;
    jacobi.initialize(preconditioner_matrix.block(1, 1));

    if (!schur_laplacian_assembled)
      schur_laplacian_amg.reset();
    else if (fresh || !schur_laplacian_amg)
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData lap_data;
        lap_data.elliptic              = true;
        lap_data.higher_order_elements = false;
        lap_data.smoother_sweeps       = 2;
        schur_laplacian_amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
        schur_laplacian_amg->initialize(schur_laplacian.block(1, 1), lap_data);
      }
    const BlockTriangularPreconditioner preconditioner(system_matrix, preconditioner_matrix.block(1, 1), amg,
                                                       jacobi, schur_laplacian_amg.get());
    // A kept hierarchy gets twice (+ 10) the iterations it took fresh; if
    // it needs more, a fresh one solves the system again from zero (the
    // iterations spent are counted), instead of grinding on to the limit.
    const unsigned int limit =
      fresh ? settings.max_linear_iterations :
              std::min(settings.max_linear_iterations, 2 * velocity_amg_fresh_iterations + 10);
    SolverControl control(limit, tolerance);
    SolverFGMRES<BlockVector> solver(control, SolverFGMRES<BlockVector>::AdditionalData(100));
    update = 0;
    try
      {
        solver.solve(system_matrix, update, system_rhs, preconditioner);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        forget_velocity_amg();
        if (!fresh && limit < settings.max_linear_iterations)
          return e.last_step + solve_linear(tolerance);
        std::ostringstream msg;
        msg << "Stokes linear solver (FGMRES): no convergence after " << e.last_step
            << " iterations, residual " << e.last_residual << " > tolerance " << tolerance;
        throw NumericalFailure(msg.str());
      }
    zero_constraints.distribute(update);
    const unsigned int iterations = control.last_step();
    if (fresh)
      velocity_amg_fresh_iterations = iterations;
    // Keep the hierarchy for the next iteration only if asked, and only
    // while it stays nearly as good as it was fresh.
    if (!settings.reuse_velocity_amg || iterations > velocity_amg_fresh_iterations + 10)
      forget_velocity_amg();
    return iterations;
  }

  template void StokesProblem<2>::Data::forget_velocity_amg();
  template void StokesProblem<3>::Data::forget_velocity_amg();
  template unsigned int StokesProblem<2>::Data::solve_linear(double);
  template unsigned int StokesProblem<3>::Data::solve_linear(double);
} // namespace granular::continuum
