#ifndef granular_continuum_time_stepping_settings_h
#define granular_continuum_time_stepping_settings_h

/**
 * @file
 * Settings of the transient solver, declared and parsed in their own
 * subsection (ASPECT style):
 *
 *   subsection Time stepping
 *     set Scheme                  = bdf2 | bdf1
 *     set Inertia                 = true     # the ρ (u·∇)u term
 *     set End time                = 1        # [s]
 *     set Initial time step       = 1e-3     # [s]
 *     set Adaptive time step      = true
 *     set Minimum time step       = 1e-9     # [s]
 *     set Maximum time step       = 0.1      # [s]
 *     set Maximum step growth     = 1.5      # [-] Δt_new/Δt_old ≤ this
 *     set CFL number              = 0        # [-] Δt ≤ C h_K/|u|_K; 0: off
 *     set Checkpoint interval     = 0        # [steps]; 0: never
 *     set Resume from checkpoint  = false
 *   end
 *
 * The nonlinear-convergence criterion of a step is that of the Stokes
 * solver (Nonlinear tolerance within Maximum nonlinear iterations): a step
 * that misses it, or whose linear solve fails, is rejected and retried with
 * Δt/2 (time_stepper.h).
 */

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace granular::continuum
{
  enum class TimeScheme
  {
    bdf1, ///< implicit Euler (first order; for comparison and order tests)
    bdf2  ///< variable-step BDF2, started by one BDF1 step
  };

  struct TimeSteppingParameters
  {
    TimeScheme   scheme             = TimeScheme::bdf2;
    bool         inertia            = true;
    double       end_time           = 1.0;   ///< [s]
    double       initial_time_step  = 1e-3;  ///< [s]
    /// false: every step is Initial time step (rejections still halve it,
    /// but it returns to the fixed value at once): the time-accuracy studies.
    bool         adaptive           = true;
    double       minimum_time_step  = 1e-9;  ///< [s] below: NumericalFailure
    double       maximum_time_step  = 0.1;   ///< [s]
    /// ≤ 1 + √2: the zero-stability bound of variable-step BDF2.
    double       maximum_step_growth = 1.5;
    double       cfl_number         = 0.0;   ///< [-]; 0 disables the limit
    unsigned int checkpoint_interval = 0;    ///< [steps]; 0: no checkpoints
    bool         resume             = false;

    /// Declares subsection "Time stepping" at the current level of prm.
    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads it back; throws InputError for inconsistent values.
    void parse_parameters(dealii::ParameterHandler &prm);
    /// Throws InputError naming the entry if a value is out of range.
    void validate() const;
  };

  std::string to_string(TimeScheme scheme);
} // namespace granular::continuum

#endif
