// TimeStepper: variable-step BDF2 with step rejection, growth and CFL
// limits (see the header for the formulas). One accepted step:
//
//  1. Δt from the proposal, capped by the CFL bound; the steps before
//     t_stop are evened out (never a long step followed by a sliver).
//  2. Assemble the transient terms: a = α/Δt, b = (β u^n − γ u^{n−1})/Δt.
//  3. Guess u^n + ω (u^n − u^{n−1}); solve at the final regularisation.
//  4. Not converged (or NumericalFailure from the linear solver, or a
//     non-finite residual): retry with Δt/2, down to Minimum time step.
#include "time_stepper_data.h"

#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/numerics/vector_tools.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace granular::continuum
{
  using namespace dealii;

  template <int dim>
  void TimeStepper<dim>::Data::reinit_vectors()
  {
    ProblemData &P = operator_data();
    current.reinit(P.owned_partitioning, P.relevant_partitioning, P.comm);
    previous.reinit(P.owned_partitioning, P.relevant_partitioning, P.comm);
    history.reinit(P.owned_partitioning, P.relevant_partitioning, P.comm);
  }

  namespace
  {
    /// min over cells of C h_K / max_q |u|: the advective step bound.
    template <int dim, class ProblemData, class Vector>
    double cfl_bound(const ProblemData &P, const Vector &u, double C)
    {
      if (C <= 0)
        return std::numeric_limits<double>::infinity();
      const double rate = advective_rate<dim>(P, u);
      return rate > 0 ? C / rate : std::numeric_limits<double>::infinity();
    }

    struct Attempt
    {
      bool        converged = false;
      SolveReport report;
      std::string failure; ///< why it was rejected
    };
  } // namespace

  template <int dim>
  TimeStepper<dim>::TimeStepper(StokesProblem<dim> &problem, const TimeSteppingParameters &settings)
    : d(std::make_unique<Data>(problem, settings))
  {
    settings.validate();
    d->time_step = settings.initial_time_step;
  }

  template <int dim>
  TimeStepper<dim>::~TimeStepper() = default;

  template <int dim>
  void TimeStepper<dim>::start_from_rest()
  {
    auto &P = d->operator_data();
    if (P.dof_handler.n_dofs() == 0)
      d->problem.setup_system();
    d->reinit_vectors();
    typename Data::BlockVector rest(P.owned_partitioning, P.comm);
    rest = 0;
    P.nonzero_constraints.distribute(rest); // u = boundary data, p = 0
    d->current  = rest;
    d->previous = rest;
    P.solution  = rest;
    d->time = 0.0, d->previous_step = 0.0, d->step_number = 0;
    d->time_step      = d->settings.initial_time_step;
    d->pressure_known = false;
    d->started        = true;
  }

  template <int dim>
  void TimeStepper<dim>::start_from(const typename StokesProblem<dim>::VelocityFunction &u0)
  {
    start_from_rest();
    auto &P = d->operator_data();
    // The velocity components of u0, pressure 0: a (dim+1)-component Function.
    class Initial : public Function<dim>
    {
    public:
      explicit Initial(const typename StokesProblem<dim>::VelocityFunction &u)
        : Function<dim>(dim + 1), u(u)
      {}
      void vector_value(const Point<dim> &x, Vector<double> &values) const override
      {
        const Tensor<1, dim> v = u(x);
        for (unsigned int k = 0; k < dim; ++k)
          values[k] = v[k];
        values[dim] = 0.0;
      }

    private:
      const typename StokesProblem<dim>::VelocityFunction &u;
    };
    typename Data::BlockVector owned(P.owned_partitioning, P.comm);
    VectorTools::interpolate(P.dof_handler, Initial(u0), owned);
    P.nonzero_constraints.distribute(owned);
    d->current  = owned;
    d->previous = owned;
    P.solution  = owned;
  }

  template <int dim>
  StepReport TimeStepper<dim>::step(const double t_stop)
  {
    Data &D = *d;
    if (!D.started)
      throw InternalError("TimeStepper::step: call start_from_rest() or load_checkpoint() first");
    auto                      &P        = D.operator_data();
    const TimeSteppingParameters &s       = D.settings;
    const double               remaining = t_stop - D.time;
    if (!(remaining > 0))
      throw InternalError("TimeStepper::step: stop time " + std::to_string(t_stop) + " s is not after t = " +
                          std::to_string(D.time) + " s");
    const auto start = std::chrono::steady_clock::now();
    using BlockVector = typename Data::BlockVector;
    BlockVector owned(P.owned_partitioning, P.comm), tmp(P.owned_partitioning, P.comm);

    StepReport report;
    report.cfl_time_step = cfl_bound<dim>(P, D.current, s.cfl_number);
    // A fixed step ignores the CFL bound (it is still reported).
    double candidate = s.adaptive ? std::min(D.time_step, report.cfl_time_step) : D.time_step;
    const bool bdf2  = s.scheme == TimeScheme::bdf2 && D.step_number > 0;

    // One attempt with step h; the solution is left in P.solution.
    auto attempt = [&](double h) {
      const double omega = bdf2 ? h / D.previous_step : 0.0;
      const double alpha = (1 + 2 * omega) / (1 + omega), beta = 1 + omega, gamma = omega * omega / (1 + omega);
      // History b = (β u^n − γ u^{n−1})/h; BDF1 (ω = 0): u^n/h.
      owned = D.current;
      owned *= beta / h;
      tmp = D.previous;
      owned.add(-gamma / h, tmp);
      D.history             = owned;
      P.transient.active           = true;
      P.transient.mass_coefficient = alpha / h;
      P.transient.history          = &D.history;
      P.transient.inertia          = s.inertia;
      P.operator_time              = D.time + h; // BDF: the operator at t^{n+1}

      Attempt a;
      try
        {
          // r_ref: the residual of the boundary data with the transient
          // terms, i.e. the scale of gravity and of ρ b. ‖R‖ ≤ tol r_ref then
          // bounds the velocity error by ~tol |u| once ρ a dominates.
          owned = 0;
          P.nonzero_constraints.distribute(owned);
          P.solution                  = owned;
          P.regularization_shear_rate = P.settings.final_regularization_shear_rate;
          const double r_ref          = P.assemble(AssemblyMode::picard, false);
          // Guess: linear extrapolation u^n + ω (u^n − u^{n−1}).
          owned = D.current;
          tmp   = D.previous;
          owned.sadd(1 + omega, -omega, tmp);
          P.solution  = owned;
          a.report    = P.solve_from_current(r_ref > 0 ? r_ref : 1.0, !D.pressure_known);
          a.converged = a.report.stages.back().converged;
          if (!a.converged)
            {
              const NonlinearStage &st = a.report.stages.back();
              std::ostringstream    m;
              m << to_string(P.settings.nonlinear_solver) << " did not converge in " << st.nonlinear_iterations
                << " iterations (residual " << st.initial_residual << " -> " << st.final_residual << " > "
                << P.settings.nonlinear_tolerance << " * " << r_ref << ")";
              a.failure = m.str();
            }
        }
      catch (const NumericalFailure &e)
        {
          a.converged = false;
          a.failure   = e.what();
        }
      P.transient.active = false;
      return a;
    };

    for (;;)
      {
        // Even out the last steps before t_stop: land exactly, or take two
        // equal halves rather than a full step and a sliver.
        double h     = candidate;
        bool   lands = false;
        if (h >= remaining * (1 - 1e-12))
          h = remaining, lands = true;
        else if (h > 0.5 * remaining)
          h = 0.5 * remaining;

        const Attempt a = attempt(h);
        if (a.converged)
          {
            D.previous = D.current;
            D.current  = P.solution;
            D.time     = lands ? t_stop : D.time + h;
            D.previous_step  = h;
            D.pressure_known = true;
            ++D.step_number;
            const NonlinearStage &st = a.report.stages.back();
            report.step                 = D.step_number;
            report.time                 = D.time;
            report.time_step            = h;
            report.nonlinear_iterations = a.report.nonlinear_iterations;
            report.linear_iterations    = a.report.linear_iterations;
            report.reference_residual   = a.report.reference_residual;
            report.final_residual       = st.final_residual;
            // Next proposal: grow only after an easy step; never more than
            // the BDF2 zero-stability ratio 1 + √2 over the step just taken
            // (which may be shorter than the candidate when it landed).
            if (!s.adaptive)
              D.time_step = s.initial_time_step;
            else
              {
                const bool easy = st.nonlinear_iterations <= P.settings.max_nonlinear_iterations / 2;
                double     next = easy ? candidate * s.maximum_step_growth : candidate;
                next            = std::min({next, s.maximum_time_step, (1 + std::sqrt(2.0) - 0.1) * h});
                D.time_step     = next;
              }
            break;
          }
        ++report.rejected_attempts;
        report.rejected_nonlinear_iterations += a.report.nonlinear_iterations;
        candidate = 0.5 * h;
        if (candidate < s.minimum_time_step)
          {
            P.solution = D.current; // the last good state stays the problem's solution
            std::ostringstream m;
            m << "time step collapsed at t = " << D.time << " s (step " << D.step_number + 1 << "): dt = " << h
              << " s rejected " << report.rejected_attempts << " times, dt/2 = " << candidate
              << " s < Minimum time step = " << s.minimum_time_step << " s; last attempt: " << a.failure;
            throw NumericalFailure(m.str());
          }
      }
    report.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

  template <int dim>
  double TimeStepper<dim>::time() const
  {
    return d->time;
  }

  template <int dim>
  double TimeStepper<dim>::next_time_step() const
  {
    return d->time_step;
  }

  template <int dim>
  unsigned int TimeStepper<dim>::step_number() const
  {
    return d->step_number;
  }

  template <int dim>
  bool TimeStepper<dim>::finished() const
  {
    return d->time >= d->settings.end_time * (1 - 1e-14);
  }

  template class TimeStepper<2>;
  template class TimeStepper<3>;
} // namespace granular::continuum
