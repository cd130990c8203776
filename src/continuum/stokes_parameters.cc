// Parameters of the nonlinear Stokes solve (subsection "Stokes solver").
#include <granular/continuum/stokes_parameters.h>
#include <granular/core/errors.h>

#include <deal.II/base/parameter_handler.h>

namespace granular::continuum
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  std::string to_string(NonlinearSolver solver)
  {
    return solver == NonlinearSolver::newton ? "newton" : "picard";
  }

  void StokesParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Stokes solver");
    prm.declare_entry("Nonlinear solver", "newton", dealii::Patterns::Selection("newton|picard"),
                      "[-] newton: Jacobian from the law's derivatives with backtracking line "
                      "search (a failed line search falls back to one Picard step); picard: "
                      "viscosity frozen at the last iterate.");
    prm.declare_entry("Nonlinear tolerance", "1e-8", Double(1e-14, 1e-1),
                      "[-] Stop when the residual l2 norm is below this fraction of the "
                      "residual of the boundary data (zero velocity inside).");
    prm.declare_entry("Maximum nonlinear iterations", "50", Integer(1, 10000),
                      "[-] Per continuation stage.");
    prm.declare_entry("Maximum line search steps", "8", Integer(0, 60),
                      "[-] Newton halves its step at most this many times.");
    prm.declare_entry("Linear tolerance", "1e-8", Double(1e-14, 1e-1),
                      "[-] FGMRES stops at this fraction of the current nonlinear residual.");
    prm.declare_entry("Maximum linear iterations", "1000", Integer(1, 100000),
                      "[-] FGMRES iterations per linear solve.");
    prm.declare_entry("Velocity preconditioner", "jacobian", dealii::Patterns::Selection("jacobian|picard"),
                      "[-] What the AMG V-cycle for the velocity block is built on: jacobian, the "
                      "system's own velocity block (with Newton, the law's derivative terms); "
                      "picard, the frozen-viscosity operator 2 eta e(u):e(v) + rho a u.v, symmetric "
                      "positive definite for any law (assembled beside the system: more memory).");
    prm.declare_entry("Reuse velocity AMG", "false", dealii::Patterns::Bool(),
                      "[-] true: the velocity block's AMG hierarchy is built at the first linear solve "
                      "of a nonlinear solve (of each time step's attempt) and reused by its later Newton "
                      "iterations; rebuilt after a solve that took 10 FGMRES iterations more than the "
                      "fresh hierarchy did, and a solve not converged within twice (+ 10) that count "
                      "is redone with a fresh one. Saves the AMG setup of most Newton iterations; the "
                      "solution changes only within the solver tolerances.");
    prm.declare_entry("Reference viscosity", "1", Double(1e-12, 1e15),
                      "[Pa s] Viscosity of the one linear Stokes solve that gives the initial guess.");
    prm.declare_entry("Initial regularization shear rate", "0", Double(0, 1e12),
                      "[1/s] First continuation value δ_0: laws are evaluated at "
                      "sqrt(|γ̇|² + δ²). Pick it of the order of the expected shear rate.");
    prm.declare_entry("Final regularization shear rate", "0", Double(0, 1e12),
                      "[1/s] Last continuation value (0: only the law's own regularization).");
    prm.declare_entry("Regularization reduction factor", "0.1", Double(1e-6, 0.99),
                      "[-] δ is multiplied by this factor from one stage to the next.");
    // The old British spellings: still read for one release, with a
    // warning that names the new entry (deal.II's deprecated aliases).
    prm.declare_alias("Initial regularization shear rate", "Initial regularisation shear rate", true);
    prm.declare_alias("Final regularization shear rate", "Final regularisation shear rate", true);
    prm.declare_alias("Regularization reduction factor", "Regularisation reduction factor", true);
    prm.leave_subsection();
  }

  void StokesParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Stokes solver");
    nonlinear_solver = prm.get("Nonlinear solver") == "newton" ? NonlinearSolver::newton : NonlinearSolver::picard;
    nonlinear_tolerance               = prm.get_double("Nonlinear tolerance");
    max_nonlinear_iterations          = prm.get_integer("Maximum nonlinear iterations");
    max_line_search_steps             = prm.get_integer("Maximum line search steps");
    linear_tolerance                  = prm.get_double("Linear tolerance");
    max_linear_iterations             = prm.get_integer("Maximum linear iterations");
    picard_velocity_preconditioner    = prm.get("Velocity preconditioner") == "picard";
    reuse_velocity_amg                = prm.get_bool("Reuse velocity AMG");
    reference_viscosity               = prm.get_double("Reference viscosity");
    initial_regularization_shear_rate = prm.get_double("Initial regularization shear rate");
    final_regularization_shear_rate   = prm.get_double("Final regularization shear rate");
    regularization_reduction_factor   = prm.get_double("Regularization reduction factor");
    prm.leave_subsection();
    validate();
  }

  void StokesParameters::validate() const
  {
    auto require = [](bool ok, const std::string &entry, const std::string &range) {
      if (!ok)
        throw InputError("Stokes solver/" + entry + ": must be " + range);
    };
    require(nonlinear_tolerance > 0 && nonlinear_tolerance < 1, "Nonlinear tolerance", "in (0, 1)");
    require(linear_tolerance > 0 && linear_tolerance < 1, "Linear tolerance", "in (0, 1)");
    require(max_nonlinear_iterations >= 1, "Maximum nonlinear iterations", ">= 1");
    require(max_linear_iterations >= 1, "Maximum linear iterations", ">= 1");
    require(reference_viscosity > 0, "Reference viscosity", "> 0 [Pa s]");
    require(initial_regularization_shear_rate >= 0, "Initial regularization shear rate", ">= 0 [1/s]");
    require(final_regularization_shear_rate >= 0, "Final regularization shear rate", ">= 0 [1/s]");
    require(regularization_reduction_factor > 0 && regularization_reduction_factor < 1,
            "Regularization reduction factor", "in (0, 1)");
    // A reduction to exactly 0 would never end: the continuation needs a floor.
    require(initial_regularization_shear_rate <= final_regularization_shear_rate ||
              final_regularization_shear_rate > 0,
            "Final regularization shear rate",
            "> 0 when the Initial regularization shear rate is > 0 (the geometric continuation cannot reach 0)");
  }
} // namespace granular::continuum
