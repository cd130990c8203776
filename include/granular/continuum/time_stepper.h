#ifndef granular_continuum_time_stepper_h
#define granular_continuum_time_stepper_h

/**
 * @file
 * Transient incompressible flow on top of a StokesProblem (the spatial
 * operator), kept separate from it so that other scenes (the two-phase
 * Rayleigh–Taylor flow) reuse it unchanged:
 *
 *   ρ (∂u/∂t + [inertia] (u·∇)u) − ∇·(2η D(u)) + ∇p = f,   ∇·u = 0.
 *
 * Time discretisation: variable-step BDF2 (BDF1 for the first step), with
 * ω = Δt_n/Δt_{n−1},
 *
 *   (α u^{n+1} − β u^n + γ u^{n−1})/Δt_n = ...,
 *   α = (1+2ω)/(1+ω),  β = 1+ω,  γ = ω²/(1+ω),
 *
 * fully implicit: η, the body force and the convective term are taken at
 * t^{n+1}; each step is one nonlinear solve (the problem's Newton or Picard
 * iteration at the final regularisation, see StokesParameters), started from
 * the linear extrapolation u^n + ω (u^n − u^{n−1}). The problem's assembly
 * gets the mass coefficient α/Δt and the history (β u^n − γ u^{n−1})/Δt
 * through its TransientTerms (src/continuum/stokes_data.h).
 *
 * Adaptivity: a step whose nonlinear iteration misses the tolerance (or
 * whose linear solver fails, NumericalFailure) is rejected and retried with
 * Δt/2; below Minimum time step the run ends with NumericalFailure giving
 * t, Δt and the last residuals. After a step that converged in at most half
 * the allowed iterations Δt grows by Maximum step growth, capped by Maximum
 * time step and the CFL limit C min_K h_K/max|u|_K.
 *
 * Checkpoints (save_checkpoint / load_checkpoint): the refined mesh via
 * p4est (parallel::distributed::Triangulation::save/load), u^n and u^{n−1}
 * via parallel::distributed::SolutionTransfer serialization, and the
 * stepper state (t, Δt, Δt_prev, step number, caller's extra numbers) as
 * exact hexadecimal floats, plus files of the caller's, all written into a
 * fresh directory that then replaces the old one by rename, so a killed run
 * always leaves one complete checkpoint. A manifest, written last, gives
 * the format version and every file's size and checksum; a checkpoint is
 * checked against it (and its state values against their ranges) before
 * anything of it is used.
 */

#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/time_stepping_parameters.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace granular::continuum
{
  /// One accepted time step.
  struct StepReport
  {
    unsigned int step                 = 0;   ///< number of accepted steps so far
    double       time                 = 0.0; ///< t^{n+1} [s]
    double       time_step            = 0.0; ///< Δt_n [s] taken
    double       cfl_time_step        = 0.0; ///< the CFL bound at t^n (inf: off or at rest) [s]
    unsigned int nonlinear_iterations = 0;   ///< of the accepted attempt
    unsigned int linear_iterations    = 0;   ///< of the accepted attempt
    unsigned int rejected_attempts    = 0;   ///< retries with Δt/2 before acceptance
    unsigned int rejected_nonlinear_iterations = 0; ///< spent in rejected attempts
    double       reference_residual   = 0.0; ///< r_ref of the convergence test
    double       final_residual       = 0.0;
    double       wall_time            = 0.0; ///< [s], all attempts
  };

  template <int dim>
  class TimeStepper
  {
  public:
    /// The problem must outlive the stepper. Throws InputError for bad settings.
    TimeStepper(StokesProblem<dim> &problem, const TimeSteppingParameters &settings);
    ~TimeStepper();

    /// Starts at t = 0 from rest (u = boundary data, p = 0; the first step
    /// begins with one linear solve that supplies the pressure). Calls
    /// problem.setup_system() if it has not been called.
    void start_from_rest();
    /// Starts at t = 0 from the interpolated velocity u0 (boundary values
    /// imposed on top), p = 0 as from rest (e.g. a Taylor–Green vortex).
    void start_from(const typename StokesProblem<dim>::VelocityFunction &u0);

    /// Advances by one accepted step that does not pass t_stop (the last
    /// steps before t_stop are evened out so that t_stop is hit exactly).
    /// Throws NumericalFailure when the step collapses below the minimum.
    StepReport step(double t_stop);

    double       time() const;
    /// The step the next call of step() will try first [s].
    double       next_time_step() const;
    unsigned int step_number() const;
    /// True once time() has reached End time.
    bool         finished() const;

    /// Writes the checkpoint into dir/checkpoint (atomic replacement, see
    /// the file comment). `extra` is stored with the state (the caller's
    /// own numbers), `files` (name -> contents) beside it. Collective.
    void save_checkpoint(const std::filesystem::path              &dir,
                         const std::map<std::string, double>      &extra = {},
                         const std::map<std::string, std::string> &files = {}) const;
    /// Restores mesh, solutions and state from dir/checkpoint into the
    /// problem (whose setup_system() need not have been called) and
    /// returns the extra numbers; `files`, if given, receives the caller's
    /// files. Throws InputError naming the file if there is none, if
    /// read_checkpoint() refuses it or if it does not fit the problem.
    /// Collective.
    std::map<std::string, double> load_checkpoint(const std::filesystem::path        &dir,
                                                  std::map<std::string, std::string> *files = nullptr);
    /// Whether dir holds a complete checkpoint.
    static bool has_checkpoint(const std::filesystem::path &dir);
    /// Checks the newest complete checkpoint of dir without a problem (a
    /// scene refuses a bad one before it writes anything): its manifest
    /// (version, every file's size and checksum) and its state values
    /// (finite, in range). Returns the state, the stepper's entries (time,
    /// time_step, step_number, ...) and the extra numbers, and fills
    /// `files`. Throws InputError naming the file and what is wrong.
    static std::map<std::string, double> read_checkpoint(const std::filesystem::path        &dir,
                                                         std::map<std::string, std::string> *files = nullptr);

  private:
    // The two-phase flow transfers u^n, u^{n−1} when it adapts the mesh.
    template <int>
    friend class TwoPhaseFlow;

    struct Data;
    std::unique_ptr<Data> d;
  };
} // namespace granular::continuum

#endif
