// Parameters of the transient solver (subsection "Time stepping").
#include <granular/continuum/time_stepping_parameters.h>
#include <granular/core/errors.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>

namespace granular::continuum
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  std::string to_string(TimeScheme scheme)
  {
    return scheme == TimeScheme::bdf2 ? "bdf2" : "bdf1";
  }

  void TimeSteppingParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    prm.declare_entry("Scheme", "bdf2", dealii::Patterns::Selection("bdf2|bdf1"),
                      "[-] bdf2: variable-step BDF2 (second order), started by one implicit Euler "
                      "step; bdf1: implicit Euler throughout (first order).");
    prm.declare_entry("Inertia", "true", Bool(),
                      "[-] Include the convective term rho (u.grad)u (Navier-Stokes); false: "
                      "unsteady Stokes.");
    prm.declare_entry("End time", "1", Double(0, 1e12), "[s] Simulated time at which the run stops.");
    prm.declare_entry("Initial time step", "1e-3", Double(1e-300, 1e12),
                      "[s] First time step; the fixed step when Adaptive time step = false.");
    prm.declare_entry("Adaptive time step", "true", Bool(),
                      "[-] true: the step grows by at most Maximum step growth after a step that "
                      "converged in at most half the allowed nonlinear iterations, limited by the "
                      "CFL number and Maximum time step; false: fixed step (time-accuracy studies).");
    prm.declare_entry("Minimum time step", "1e-9", Double(1e-300, 1e12),
                      "[s] A rejected step is retried with half the step; below this the run ends "
                      "with a numerical failure (exit 3).");
    prm.declare_entry("Maximum time step", "0.1", Double(1e-300, 1e12), "[s] Upper bound of the step.");
    prm.declare_entry("Maximum step growth", "1.5", Double(1.0, 1.0 + std::sqrt(2.0)),
                      "[-] Bound on dt_new/dt_old; at most 1 + sqrt(2), where variable-step BDF2 "
                      "stops being zero-stable.");
    prm.declare_entry("CFL number", "0", Double(0, 1e6),
                      "[-] dt <= C min_K h_K/max|u|_K over the cells; 0 switches the limit off.");
    prm.declare_entry("Checkpoint interval", "0", Integer(0, 1000000000),
                      "[steps] Write a restart checkpoint (mesh, solutions, stepper state) every this "
                      "many accepted steps; 0: never.");
    prm.declare_entry("Resume from checkpoint", "false", Bool(),
                      "[-] Start from the checkpoint in the output directory instead of from rest.");
    prm.leave_subsection();
  }

  void TimeSteppingParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    scheme              = prm.get("Scheme") == "bdf2" ? TimeScheme::bdf2 : TimeScheme::bdf1;
    inertia             = prm.get_bool("Inertia");
    end_time            = prm.get_double("End time");
    initial_time_step   = prm.get_double("Initial time step");
    adaptive            = prm.get_bool("Adaptive time step");
    minimum_time_step   = prm.get_double("Minimum time step");
    maximum_time_step   = prm.get_double("Maximum time step");
    maximum_step_growth = prm.get_double("Maximum step growth");
    cfl_number          = prm.get_double("CFL number");
    checkpoint_interval = prm.get_integer("Checkpoint interval");
    resume              = prm.get_bool("Resume from checkpoint");
    prm.leave_subsection();
    validate();
  }

  void TimeSteppingParameters::validate() const
  {
    auto require = [](bool ok, const std::string &entry, const std::string &range) {
      if (!ok)
        throw InputError("Time stepping/" + entry + ": must be " + range);
    };
    require(end_time > 0, "End time", "> 0 [s]");
    require(initial_time_step > 0, "Initial time step", "> 0 [s]");
    require(minimum_time_step > 0 && minimum_time_step <= initial_time_step, "Minimum time step",
            "> 0 and <= Initial time step [s]");
    require(maximum_time_step >= initial_time_step, "Maximum time step", ">= Initial time step [s]");
    require(maximum_step_growth >= 1 && maximum_step_growth <= 1 + std::sqrt(2.0), "Maximum step growth",
            "in [1, 1 + sqrt(2)] (variable-step BDF2 zero-stability)");
    require(cfl_number >= 0, "CFL number", ">= 0 (0: off)");
  }
} // namespace granular::continuum
