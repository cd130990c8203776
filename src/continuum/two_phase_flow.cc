// TwoPhaseFlow: the flow step, the phase advection, the interface-adaptive
// mesh and the sampling the analysis needs (see the header for the order
// of one step and the splitting).
#include "two_phase_flow_data.h"

#include <granular/continuum/two_phase_flow.h>
#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/fe/mapping_q1.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    void require(bool ok, const std::string &entry, const std::string &allowed, double value)
    {
      if (!ok)
        throw InputError(entry + ": must be " + allowed + ", got " + std::to_string(value));
    }
  } // namespace

  void TwoPhaseOptions::validate(const TimeSteppingParameters &stepping) const
  {
    require(maximum_level >= minimum_level, "Adaptive refinement/Maximum level",
            ">= Minimum level (" + std::to_string(minimum_level) + ")", maximum_level);
    require(adapt_interval >= 1, "Adaptive refinement/Interval", ">= 1", adapt_interval);
    require(refinement_threshold > 0 && refinement_threshold < 1, "Adaptive refinement/Refinement threshold",
            "in (0, 1)", refinement_threshold);
    require(stepping.cfl_number > 0, "Time stepping/CFL number",
            "> 0 for a two-phase flow (the phase is advected)", stepping.cfl_number);
    stepping.validate();
  }

  template <int dim>
  TwoPhaseFlow<dim>::TwoPhaseFlow(MPI_Comm comm, BoxGeometry geometry, const BoundaryConditions &bcs,
                                  std::shared_ptr<const MaterialModel<dim>> material,
                                  const StokesParameters &stokes, const TimeSteppingParameters &stepping,
                                  const TwoPhaseOptions &settings)
  {
    settings.validate(stepping);
    geometry.global_refinements = settings.minimum_level;
    d = std::make_unique<Data>(comm, geometry, bcs, std::move(material), stokes, stepping, settings);
    if (stepping.inertia)
      d->stepper = std::make_unique<TimeStepper<dim>>(d->problem, stepping);
    std::vector<bool> periodic(dim, false);
    for (unsigned int k = 0; k < dim; ++k)
      periodic[k] = bcs.at(2 * k).kind == BoundaryKind::periodic;
    d->periodic = periodic;
    PhaseFieldOptions ps;
    ps.entropy_beta     = settings.entropy_beta;
    ps.entropy_c_R      = settings.entropy_c_R;
    ps.solver_tolerance = settings.phase_solver_tolerance;
    d->phase            = std::make_unique<PhaseField<dim>>(d->problem.d->triangulation, periodic, ps);
    // A closed bed: the contact pressure is zero at its top (the lid), not
    // zero on average; the yield stress μ_s P depends on the level.
    d->problem.d->pressure_reference_boundary = 2 * dim - 1;
  }

  template <int dim>
  TwoPhaseFlow<dim>::~TwoPhaseFlow() = default;

  template <int dim>
  void TwoPhaseFlow<dim>::enable_darcy_gas(const DarcyGasParameters &parameters)
  {
    d->gas = std::make_unique<DarcyGas<dim>>(d->problem.d->triangulation, d->periodic, parameters);
  }

  namespace
  {
    /// Flags cells for the interface band: a cell is in it if c varies by
    /// more than the threshold on it or on a cell sharing a vertex with it.
    /// Returns the number of flagged cells on this rank.
    template <int dim>
    unsigned int flag_interface_band(Triangulation<dim> &tria, const PhaseField<dim> &phase,
                                     const TwoPhaseOptions &s, bool coarsen)
    {
      std::vector<bool> marked(tria.n_vertices(), false);
      for (const auto &cell : tria.active_cell_iterators())
        if (!cell->is_artificial() && phase.variation_on_cell(cell) > s.refinement_threshold)
          for (const unsigned int v : cell->vertex_indices())
            marked[cell->vertex_index(v)] = true;
      unsigned int flagged = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            bool band = false;
            for (const unsigned int v : cell->vertex_indices())
              band = band || marked[cell->vertex_index(v)];
            const unsigned int level = cell->level();
            if (band && level < s.maximum_level)
              cell->set_refine_flag(), ++flagged;
            else if (coarsen && !band && level > s.minimum_level)
              cell->set_coarsen_flag(), ++flagged;
          }
      return flagged;
    }
  } // namespace

  template <int dim>
  void TwoPhaseFlow<dim>::start(const PhaseFunction &c0)
  {
    auto &P = *d->problem.d;
    P.make_grid();
    P.setup_dofs();
    d->phase->setup_dofs();
    d->phase->interpolate(c0);
    // Refine towards the initial interface, re-interpolating c0 each time
    // (no transfer needed: nothing has been computed yet).
    for (unsigned int r = d->settings.minimum_level; d->settings.adaptive && r < d->settings.maximum_level; ++r)
      {
        const unsigned int flagged = flag_interface_band(P.triangulation, *d->phase, d->settings, false);
        if (Utilities::MPI::sum(flagged, d->comm) == 0)
          break;
        P.triangulation.execute_coarsening_and_refinement();
        P.setup_dofs();
        d->phase->setup_dofs();
        d->phase->interpolate(c0);
      }
    d->connect_phase_to_material();
    d->solve_gas();
    if (d->stepper)
      d->stepper->start_from_rest();
    else
      {
        typename StokesProblem<dim>::Data::BlockVector rest(P.owned_partitioning, P.comm);
        rest = 0;
        P.nonzero_constraints.distribute(rest);
        P.solution   = rest;
        d->next_step = d->stepping.initial_time_step;
      }
    d->time = 0, d->previous_step = 0, d->step_number = 0, d->solved_once = false;
    d->field_series = io::PvdCollection(std::filesystem::path());
  }

  template <int dim>
  TwoPhaseStepReport TwoPhaseFlow<dim>::step(const double t_stop)
  {
    auto              &P         = *d->problem.d;
    const double       remaining = t_stop - d->time;
    if (!(remaining > 0))
      throw std::logic_error("TwoPhaseFlow::step: stop time is not after the current time");
    const auto         start = std::chrono::steady_clock::now();
    TwoPhaseStepReport report;
    StepReport        &flow = report.flow;
    d->gas_wall_time = 0;

    if (d->stepper)
      {
        const double guess = std::min(d->stepper->next_time_step(), remaining);
        d->phase->extrapolate(d->previous_step > 0 ? guess / d->previous_step : 0.0);
        report.gas_iterations = d->solve_gas();
        flow = d->stepper->step(t_stop);
        P.solution = d->stepper->d->current;
      }
    else
      {
        // Quasi-static: Δt from the CFL bound of the last velocity.
        const double rate = advective_rate<dim>(P, P.solution);
        const double cfl  = d->stepping.cfl_number;
        double       h    = std::min(d->next_step, d->stepping.maximum_time_step);
        if (rate > 0)
          h = std::min(h, cfl / rate);
        flow.cfl_time_step = rate > 0 ? cfl / rate : std::numeric_limits<double>::infinity();
        if (h >= remaining * (1 - 1e-12))
          h = remaining;
        else if (h > 0.5 * remaining)
          h = 0.5 * remaining;
        if (h < d->stepping.minimum_time_step)
          {
            std::ostringstream m;
            m << "time step collapsed at t = " << d->time << " s: the CFL bound gives dt = " << h
              << " s < Minimum time step = " << d->stepping.minimum_time_step << " s (max |u|/h = " << rate
              << " 1/s)";
            throw NumericalFailure(m.str());
          }
        d->phase->extrapolate(d->previous_step > 0 ? h / d->previous_step : 0.0);
        report.gas_iterations = d->solve_gas();
        P.operator_time = d->time + h;
        SolveReport sr;
        if (!d->solved_once)
          sr = d->problem.solve();
        else
          {
            // r_ref as in a steady solve: the residual of the boundary data.
            using BlockVector = typename StokesProblem<dim>::Data::BlockVector;
            const BlockVector warm = P.solution;
            BlockVector       bc(P.owned_partitioning, P.comm);
            bc = 0;
            P.nonzero_constraints.distribute(bc);
            P.solution                  = bc;
            P.regularization_shear_rate = P.settings.final_regularization_shear_rate;
            const double r_ref          = P.assemble(AssemblyMode::picard, false);
            P.solution                  = warm;
            sr = P.solve_from_current(r_ref > 0 ? r_ref : 1.0, false);
            if (!sr.stages.back().converged)
              {
                std::ostringstream m;
                m << "quasi-static Stokes solve at t = " << d->time + h << " s did not converge: "
                  << sr.nonlinear_iterations << " iterations, residual " << sr.stages.back().initial_residual
                  << " -> " << sr.stages.back().final_residual << " > " << P.settings.nonlinear_tolerance << " * "
                  << r_ref;
                throw NumericalFailure(m.str());
              }
          }
        d->solved_once            = true;
        flow.time_step            = h;
        flow.nonlinear_iterations = sr.nonlinear_iterations;
        flow.linear_iterations    = sr.linear_iterations;
        flow.reference_residual   = sr.reference_residual;
        flow.final_residual       = sr.final_residual;
        flow.time                 = h == remaining ? t_stop : d->time + h;
        flow.step                 = d->step_number + 1;
        d->next_step              = std::min(h * d->stepping.maximum_step_growth, d->stepping.maximum_time_step);
      }

    // The phase follows the new velocity over the same step.
    report.phase_iterations = d->phase->advance(P.dof_handler, P.solution, flow.time_step, d->previous_step);
    d->previous_step        = flow.time_step;
    d->time                 = flow.time;
    ++d->step_number;

    if (d->settings.adaptive && d->step_number % d->settings.adapt_interval == 0)
      {
        adapt_mesh();
        report.adapted = true;
      }
    const TwoPhaseStepReport m = measure();
    report.volume_heavy = m.volume_heavy, report.volume_light = m.volume_light;
    report.phase_min = m.phase_min, report.phase_max = m.phase_max;
    report.v_rms = m.v_rms, report.u_max = m.u_max, report.n_dofs = m.n_dofs;
    report.gas_floor_pressure = m.gas_floor_pressure;
    report.gas_wall_time      = d->gas_wall_time;
    flow.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

  template <int dim>
  void TwoPhaseFlow<dim>::adapt_mesh()
  {
    auto &P = *d->problem.d;
    using BlockVector = typename StokesProblem<dim>::Data::BlockVector;
    using Vector      = typename PhaseField<dim>::Vector;
    flag_interface_band(P.triangulation, *d->phase, d->settings, true);
    P.triangulation.prepare_coarsening_and_refinement();

    // u^n, u^{n−1} of the stepper (or the quasi-static velocity) and
    // c^n, c^{n−1} go to the new mesh together.
    std::vector<const BlockVector *> flow_in;
    if (d->stepper)
      flow_in = {&d->stepper->d->current, &d->stepper->d->previous};
    else
      flow_in = {&P.solution};
    parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(P.dof_handler);
    flow_transfer.prepare_for_coarsening_and_refinement(flow_in);
    const std::vector<const Vector *> phase_in{&d->phase->current(), &d->phase->previous()};
    parallel::distributed::SolutionTransfer<dim, Vector> phase_transfer(d->phase->dofs());
    phase_transfer.prepare_for_coarsening_and_refinement(phase_in);

    P.triangulation.execute_coarsening_and_refinement();

    P.setup_dofs();
    std::vector<BlockVector> flow_out(flow_in.size(), BlockVector(P.owned_partitioning, P.comm));
    std::vector<BlockVector *> flow_ptr;
    for (auto &v : flow_out)
      flow_ptr.push_back(&v);
    flow_transfer.interpolate(flow_ptr);
    for (auto &v : flow_out)
      P.nonzero_constraints.distribute(v);
    if (d->stepper)
      {
        d->stepper->d->reinit_vectors();
        d->stepper->d->current  = flow_out[0];
        d->stepper->d->previous = flow_out[1];
      }
    P.solution = flow_out[0];

    d->phase->setup_dofs();
    const IndexSet owned = d->phase->dofs().locally_owned_dofs();
    Vector         c_now(owned, d->comm), c_old(owned, d->comm);
    std::vector<Vector *> phase_out{&c_now, &c_old};
    phase_transfer.interpolate(phase_out);
    d->phase->current()  = c_now;
    d->phase->previous() = c_old;
    d->phase->finish_transfer();
    d->rebuild_mesh_in_canonical_order();
    // The gas pressure lives on the same mesh: solved again on the new one,
    // so that what reads it before the next step (the fields written after
    // this step, a checkpoint on a signal) does not read a DoF layout of the
    // old mesh. The next step solves it afresh from its own phase, so the
    // flow does not change.
    d->solve_gas();
  }

  template <int dim>
  void TwoPhaseFlow<dim>::set_scratch_directory(const std::filesystem::path &dir)
  {
    d->scratch_directory = dir;
  }

  template <int dim>
  TwoPhaseStepReport TwoPhaseFlow<dim>::measure() const
  {
    const auto         &P = *d->problem.d;
    TwoPhaseStepReport  r;
    const PhaseMeasures m = d->phase->measures();
    r.volume_heavy = m.volume_heavy, r.volume_light = m.volume_light;
    r.phase_min = m.minimum, r.phase_max = m.maximum;
    const FEValuesExtractors::Vector velocities(0);
    const QGauss<dim>                quadrature(3);
    FEValues<dim>                    values(P.fe, quadrature, update_values | update_JxW_values);
    std::vector<Tensor<1, dim>>      u(quadrature.size());
    double                           ke = 0, volume = 0, u_max = 0;
    for (const auto &cell : P.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values[velocities].get_function_values(P.solution, u);
          for (unsigned int q = 0; q < u.size(); ++q)
            {
              ke += u[q].norm_square() * values.JxW(q);
              volume += values.JxW(q);
              u_max = std::max(u_max, u[q].norm());
            }
        }
    r.v_rms  = std::sqrt(Utilities::MPI::sum(ke, d->comm) / Utilities::MPI::sum(volume, d->comm));
    r.u_max  = Utilities::MPI::max(u_max, d->comm);
    r.n_dofs = n_dofs();
    if (d->gas)
      r.gas_floor_pressure = d->gas->floor_pressure();
    return r;
  }

  template <int dim>
  double TwoPhaseFlow<dim>::time() const
  {
    return d->time;
  }

  template <int dim>
  unsigned int TwoPhaseFlow<dim>::step_number() const
  {
    return d->step_number;
  }

  template <int dim>
  bool TwoPhaseFlow<dim>::finished() const
  {
    return d->time >= d->stepping.end_time * (1 - 1e-14);
  }

  template <int dim>
  unsigned long TwoPhaseFlow<dim>::n_dofs() const
  {
    return d->problem.n_dofs() + d->phase->n_dofs();
  }

  template <int dim>
  double TwoPhaseFlow<dim>::min_cell_size() const
  {
    return d->problem.min_cell_size();
  }

  template class TwoPhaseFlow<2>;
  template class TwoPhaseFlow<3>;
} // namespace granular::continuum
