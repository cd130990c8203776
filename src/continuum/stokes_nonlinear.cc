// StokesProblem::solve: the nonlinear iteration.
//
//  1. Initial guess: the boundary values, then one linear Stokes solve with
//     η ≡ reference viscosity (step-57's initial Stokes solution). For a
//     μ(I) chute this already gives the exact lithostatic pressure, which a
//     zero state (P floored everywhere, η ≈ 0) could not linearise around.
//  2. Continuation in δ: δ_0, δ_0 r, ..., δ_final, each stage started from
//     the previous one. Intermediate stages stop at a looser tolerance
//     (max(tol, 1e-4)): they only have to give the next a good start.
//  3. In each stage, x ← x + α Δx with J Δx = −R(x):
//     Picard: J = frozen-η operator, α = 1 (x_new = A(x)⁻¹ b exactly);
//     Newton: J = Jacobian; α halved until ‖R‖ decreases by (1 − 1e-4 α)
//     (Armijo on the residual norm); if that fails, a Picard step instead.
#include "stokes_data.h"

#include <granular/core/errors.h>

#include <chrono>
#include <sstream>

namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    std::vector<double> continuation_schedule(const StokesParameters &s)
    {
      std::vector<double> deltas;
      const double        last = s.final_regularization_shear_rate;
      for (double delta = s.initial_regularization_shear_rate; delta > last * (1 + 1e-12);
           delta *= s.regularization_reduction_factor)
        deltas.push_back(delta);
      deltas.push_back(last);
      return deltas;
    }
  } // namespace

  namespace
  {
    // The stage helpers take the private Data type by deduction, so they
    // need not be members (and stokes_data.h, included by every phase, stays
    // unchanged when the iteration does).

    /// One step x ← x + αΔx of the current stage; returns the new residual.
    template <class Data, class Vector, class LinearTolerance>
    double nonlinear_step(Data &D, Vector &x, Vector &trial, double residual, bool newton,
                          const LinearTolerance &linear_tolerance, NonlinearStage &stage)
    {
      stage.linear_iterations += D.solve_linear(linear_tolerance(residual));
      bool accepted = !newton;
      if (!newton)
        {
          trial = x;
          trial += D.update;
        }
      for (unsigned int ls = 0; newton && ls <= D.settings.max_line_search_steps; ++ls)
        {
          const double alpha = std::pow(0.5, ls);
          trial              = x;
          trial.add(alpha, D.update);
          D.normalise_pressure(trial);
          D.solution = trial;
          if (D.assemble(AssemblyMode::newton, false) < (1 - 1e-4 * alpha) * residual)
            {
              accepted = true;
              break;
            }
        }
      if (!accepted)
        {
          // Newton direction useless here: one Picard step from x.
          ++stage.picard_fallbacks;
          D.solution     = x;
          const double r = D.assemble(AssemblyMode::picard, true);
          stage.linear_iterations += D.solve_linear(linear_tolerance(r));
          trial = x;
          trial += D.update;
        }
      D.normalise_pressure(trial);
      x          = trial;
      D.solution = x;
      return D.assemble(newton ? AssemblyMode::newton : AssemblyMode::picard, true);
    }

    /// Iterates at one continuation value δ until ‖R‖ ≤ tol · r_ref.
    template <class Data, class Vector, class LinearTolerance>
    NonlinearStage continuation_stage(Data &D, Vector &x, Vector &trial, double delta, double tol,
                                      double r_ref, const LinearTolerance &linear_tolerance)
    {
      const bool     newton = D.settings.nonlinear_solver == NonlinearSolver::newton;
      NonlinearStage stage;
      stage.regularization_shear_rate = D.regularization_shear_rate = delta;
      double residual = stage.initial_residual =
        D.assemble(newton ? AssemblyMode::newton : AssemblyMode::picard, true);
      while (residual > tol * r_ref && stage.nonlinear_iterations < D.settings.max_nonlinear_iterations)
        {
          ++stage.nonlinear_iterations;
          residual = nonlinear_step(D, x, trial, residual, newton, linear_tolerance, stage);
        }
      stage.final_residual = residual;
      stage.converged      = residual <= tol * r_ref;
      return stage;
    }

    /// The initial guess: one linear solve with η ≡ reference viscosity.
    template <class Data, class Vector, class LinearTolerance>
    NonlinearStage reference_stage(Data &D, Vector &x, const LinearTolerance &linear_tolerance)
    {
      NonlinearStage stage;
      stage.regularization_shear_rate = D.regularization_shear_rate;
      stage.initial_residual          = D.assemble(AssemblyMode::reference, true);
      stage.linear_iterations         = D.solve_linear(linear_tolerance(stage.initial_residual));
      stage.nonlinear_iterations      = 1;
      x += D.update;
      D.normalise_pressure(x);
      D.solution           = x;
      stage.final_residual = D.assemble(AssemblyMode::picard, false);
      stage.converged      = true;
      return stage;
    }
  } // namespace

  template <int dim>
  SolveReport StokesProblem<dim>::solve()
  {
    Data       &D     = *d;
    const auto  start = std::chrono::steady_clock::now();
    const auto &s     = D.settings;
    SolveReport report;
    report.n_dofs = D.dof_handler.n_dofs();

    const std::vector<double> deltas = continuation_schedule(s);
    typename Data::BlockVector x(D.owned_partitioning, D.comm), trial(D.owned_partitioning, D.comm);
    x = 0;
    D.nonzero_constraints.distribute(x);
    D.solution                  = x;
    D.regularization_shear_rate = deltas.front();
    // The scale of "converged": the material residual of the boundary data.
    report.reference_residual = D.assemble(AssemblyMode::picard, false);
    const double r_ref        = report.reference_residual > 0 ? report.reference_residual : 1.0;
    // FGMRES to a fraction of the current residual, but never below a tenth
    // of the nonlinear target: near convergence ‖R‖ approaches round-off,
    // and asking 1e-10 of that would only stall the Krylov solver.
    const auto linear_tolerance = [&](double residual) {
      return std::max(s.linear_tolerance * residual, 0.1 * s.nonlinear_tolerance * r_ref);
    };

    D.forget_velocity_amg();
    const unsigned int builds_before = D.velocity_amg_builds;
    report.stages.push_back(reference_stage(D, x, linear_tolerance));
    report.linear_iterations += report.stages.back().linear_iterations;
    D.forget_velocity_amg(); // built on η_ref, unlike anything that follows
    for (std::size_t k = 0; k < deltas.size(); ++k)
      {
        const bool           last  = k + 1 == deltas.size();
        const double         tol   = last ? s.nonlinear_tolerance : std::max(s.nonlinear_tolerance, 1e-4);
        const NonlinearStage stage = continuation_stage(D, x, trial, deltas[k], tol, r_ref, linear_tolerance);
        report.nonlinear_iterations += stage.nonlinear_iterations;
        report.linear_iterations += stage.linear_iterations;
        report.stages.push_back(stage);
        // Only the last stage must converge: earlier ones just feed it.
        if (last && !stage.converged)
          {
            std::ostringstream msg;
            msg << "Stokes " << to_string(s.nonlinear_solver) << " iteration did not converge: stage "
                << k + 1 << "/" << deltas.size() << " (regularization shear rate " << deltas[k]
                << " 1/s), " << stage.nonlinear_iterations << " nonlinear and "
                << stage.linear_iterations << " linear iterations, residual "
                << stage.initial_residual << " -> " << stage.final_residual << " > " << tol << " * "
                << r_ref << " (" << stage.picard_fallbacks << " failed line searches)";
            last_report = report;
            throw NumericalFailure(msg.str());
          }
      }
    report.final_residual = report.stages.back().final_residual;
    report.velocity_amg_builds = D.velocity_amg_builds - builds_before;
    report.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    last_report = report;
    return report;
  }

  template <int dim>
  SolveReport StokesProblem<dim>::Data::solve_from_current(const double r_ref, const bool reference_first)
  {
    const auto  start = std::chrono::steady_clock::now();
    const auto &s     = settings;
    SolveReport report;
    report.n_dofs             = dof_handler.n_dofs();
    report.reference_residual = r_ref;
    BlockVector x(owned_partitioning, comm), trial(owned_partitioning, comm);
    x = solution;
    nonzero_constraints.distribute(x); // the guess may violate the boundary data
    solution = x;
    const auto linear_tolerance = [&](double residual) {
      return std::max(s.linear_tolerance * residual, 0.1 * s.nonlinear_tolerance * r_ref);
    };
    // A time step starts close to its solution (the previous step, or its
    // extrapolation), so the continuation in δ is not repeated: only the
    // final value, as in the last stage of solve().
    regularization_shear_rate = s.final_regularization_shear_rate;
    // Each attempt builds its own preconditioners: a retried or resumed step
    // then repeats exactly what the first attempt would have done.
    forget_velocity_amg();
    const unsigned int builds_before = velocity_amg_builds;
    if (reference_first)
      {
        report.stages.push_back(reference_stage(*this, x, linear_tolerance));
        report.linear_iterations += report.stages.back().linear_iterations;
        forget_velocity_amg(); // built on η_ref, unlike anything that follows
      }
    const NonlinearStage stage = continuation_stage(*this, x, trial, s.final_regularization_shear_rate,
                                                    s.nonlinear_tolerance, r_ref, linear_tolerance);
    report.stages.push_back(stage);
    report.nonlinear_iterations += stage.nonlinear_iterations;
    report.linear_iterations += stage.linear_iterations;
    report.final_residual      = stage.final_residual;
    report.velocity_amg_builds = velocity_amg_builds - builds_before;
    report.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

  template SolveReport StokesProblem<2>::Data::solve_from_current(double, bool);
  template SolveReport StokesProblem<3>::Data::solve_from_current(double, bool);
  template SolveReport StokesProblem<2>::solve();
  template SolveReport StokesProblem<3>::solve();
} // namespace granular::continuum
