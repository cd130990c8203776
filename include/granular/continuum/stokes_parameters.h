#ifndef granular_continuum_stokes_settings_h
#define granular_continuum_stokes_settings_h

/**
 * @file
 * Settings of the nonlinear Stokes solve, declared and parsed in their own
 * subsection (ASPECT style):
 *
 *   subsection Stokes solver
 *     set Nonlinear solver                  = newton | picard
 *     set Nonlinear tolerance               = 1e-8
 *     set Maximum nonlinear iterations      = 50
 *     set Maximum line search steps         = 8
 *     set Linear tolerance                  = 1e-8
 *     set Maximum linear iterations         = 1000
 *     set Reference viscosity               = 1
 *     set Initial regularization shear rate = 0
 *     set Final regularization shear rate   = 0
 *     set Regularization reduction factor   = 0.1
 *   end
 */

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace granular::continuum
{
  enum class NonlinearSolver
  {
    picard, ///< η frozen at the last iterate; linear convergence
    newton  ///< full Jacobian from the law's derivatives + backtracking
  };

  struct StokesParameters
  {
    NonlinearSolver nonlinear_solver = NonlinearSolver::newton;
    /// Stop when ‖R‖ ≤ tol ‖R(initial guess)‖ (l2 norm of the residual).
    double       nonlinear_tolerance          = 1e-8;
    unsigned int max_nonlinear_iterations     = 50;
    /// Newton halves the step up to this many times; if the residual still
    /// has not decreased it takes a Picard step instead.
    unsigned int max_line_search_steps        = 8;
    /// FGMRES stops at ‖r‖ ≤ max(tol ‖R‖, 0.1 nonlinear_tolerance ‖R_ref‖).
    double       linear_tolerance             = 1e-8;
    unsigned int max_linear_iterations        = 1000;
    /// The matrix the velocity block's AMG is built on: false, the system
    /// matrix's own velocity block (the Newton Jacobian's, with the law's
    /// derivative terms); true, the Picard operator 2η ε(v):ε(u) + ρ a u·v
    /// (symmetric positive definite however shear-thinning the law is: the
    /// Jacobian's block nearly loses definiteness where the stress barely
    /// depends on the rate, as in μ(I) at small I).
    bool         picard_velocity_preconditioner = false;
    /// Keep the velocity block's AMG hierarchy from one Newton iteration to
    /// the next within a solve (a time step's attempt). It is dropped after
    /// a solve that took more than 10 FGMRES iterations beyond its fresh
    /// count, and a kept one that has not converged within twice (+ 10) that
    /// count is dropped and the system solved again with a fresh one. Every
    /// solve and every time-step attempt starts with a fresh one, so a
    /// resumed run repeats the uninterrupted run.
    bool         reuse_velocity_amg = false;
    /// η_ref [Pa s] of the one linear Stokes solve that gives the initial
    /// guess (step-57's "initial Stokes solution").
    double       reference_viscosity          = 1.0;
    /// Continuation in δ [1/s] (MaterialInputs::regularization_shear_rate):
    /// δ_0, δ_0 r, δ_0 r², ... down to δ_final. δ_0 ≤ δ_final: one stage.
    double       initial_regularization_shear_rate = 0.0;
    double       final_regularization_shear_rate   = 0.0;
    double       regularization_reduction_factor   = 0.1;

    /// Declares subsection "Stokes solver" at the current level of prm.
    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads it back; throws InputError for inconsistent values.
    void parse_parameters(dealii::ParameterHandler &prm);
    /// Throws InputError naming the entry if a value is out of range.
    void validate() const;
  };

  std::string to_string(NonlinearSolver solver);
} // namespace granular::continuum

#endif
