// PhaseField: the advected two-phase indicator (see phase_field.h for the
// discretisation and why it conserves each phase's volume).
//
// One BDF step, ω = Δt_n/Δt_{n−1}, α = (1+2ω)/(1+ω), β = 1+ω, γ = ω²/(1+ω):
//
//   ∫ φ (α c − β c^n + γ c^{n−1})/Δt + ∫ φ u·∇c + Σ_K ν_K ∫_K ∇φ·∇c = 0.
#include "phase_field.h"

#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    /// The same cell of the shared triangulation, as a cell of `dofs`.
    template <int dim>
    typename DoFHandler<dim>::active_cell_iterator on(const DoFHandler<dim>                            &dofs,
                                                      const typename Triangulation<dim>::cell_iterator &cell)
    {
      return {&dofs.get_triangulation(), cell->level(), cell->index(), &dofs};
    }

    /// c^n, c^{n−1} and the flow velocity at one cell's quadrature points:
    /// what both the entropy viscosity and the advection step read.
    template <int dim, class Vector, class BlockVector>
    struct CellState
    {
      CellState(const FiniteElement<dim> &fe, const DoFHandler<dim> &stokes_dofs, const Quadrature<dim> &quadrature,
                UpdateFlags flags)
        : values(fe, quadrature, flags), flow(stokes_dofs.get_fe(), quadrature, update_values), stokes_dofs(stokes_dofs)
        , c_now(quadrature.size()), c_old(quadrature.size()), u(quadrature.size())
      {}

      void reinit(const typename DoFHandler<dim>::active_cell_iterator &cell, const Vector &current,
                  const Vector &previous, const BlockVector &stokes_solution)
      {
        values.reinit(cell);
        flow.reinit(on(stokes_dofs, cell));
        flow[FEValuesExtractors::Vector(0)].get_function_values(stokes_solution, u);
        values.get_function_values(current, c_now);
        values.get_function_values(previous, c_old);
      }

      FEValues<dim>               values, flow;
      const DoFHandler<dim>      &stokes_dofs;
      std::vector<double>         c_now, c_old;
      std::vector<Tensor<1, dim>> u;
    };
  } // namespace

  template <int dim>
  PhaseField<dim>::PhaseField(const parallel::distributed::Triangulation<dim> &triangulation,
                              const std::vector<bool>                          &periodic_axes,
                              const PhaseFieldOptions                         &settings)
    : triangulation(triangulation)
    , periodic_axes(periodic_axes)
    , settings(settings)
    , comm(triangulation.get_communicator())
    , fe(1)
    , dof_handler(triangulation)
  {}

  template <int dim>
  void PhaseField<dim>::setup_dofs()
  {
    dof_handler.distribute_dofs(fe);
    owned = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    constraints.clear();
    constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    for (unsigned int k = 0; k < dim; ++k)
      if (k < periodic_axes.size() && periodic_axes[k])
        DoFTools::make_periodicity_constraints(dof_handler, 2 * k, 2 * k + 1, k, constraints);
    constraints.close();

    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
    matrix.reinit(owned, owned, dsp, comm);

    current_.reinit(owned, relevant, comm);
    previous_.reinit(owned, relevant, comm);
    extrapolated_.reinit(owned, relevant, comm);
    rhs.reinit(owned, comm);
    solution.reinit(owned, comm);
    cached_values.reset();
  }

  template <int dim>
  void PhaseField<dim>::interpolate(const std::function<double(const Point<dim> &)> &c0)
  {
    class Initial : public Function<dim>
    {
    public:
      explicit Initial(const std::function<double(const Point<dim> &)> &f) : f(f) {}
      double value(const Point<dim> &p, unsigned int) const override { return f(p); }

    private:
      const std::function<double(const Point<dim> &)> &f;
    };
    VectorTools::interpolate(dof_handler, Initial(c0), solution);
    constraints.distribute(solution);
    current_      = solution;
    previous_     = solution;
    extrapolated_ = solution;
  }

  template <int dim>
  void PhaseField<dim>::finish_transfer()
  {
    for (Vector *v : {&current_, &previous_})
      {
        solution = *v;
        constraints.distribute(solution);
        *v = solution;
      }
    extrapolated_ = current_;
  }

  template <int dim>
  void PhaseField<dim>::extrapolate(const double omega)
  {
    solution = current_;
    if (omega != 0)
      {
        rhs = previous_;
        solution.sadd(1 + omega, -omega, rhs);
      }
    extrapolated_ = solution;
  }

  template <int dim>
  std::vector<double> PhaseField<dim>::entropy_viscosity(const DoFHandler<dim> &stokes_dofs,
                                                         const BlockVector     &stokes_solution,
                                                         const double           dt_previous) const
  {
    const QGauss<dim>                quadrature(2);
    FEValues<dim>                    values(fe, quadrature, update_values | update_gradients | update_JxW_values);
    const unsigned int               n_q = quadrature.size();
    std::vector<double>              c_now(n_q);
    std::vector<Tensor<1, dim>>      grad_now(n_q), grad_old(n_q);

    // Global scales: the mean of c (for E) and the range of E.
    double integral = 0, volume = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(current_, c_now);
          for (unsigned int q = 0; q < n_q; ++q)
            integral += c_now[q] * values.JxW(q), volume += values.JxW(q);
        }
    const double c_mean = Utilities::MPI::sum(integral, comm) / Utilities::MPI::sum(volume, comm);
    double       e_min = std::numeric_limits<double>::max(), e_max = -e_min, e_integral = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(current_, c_now);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const double e = 0.5 * (c_now[q] - c_mean) * (c_now[q] - c_mean);
              e_min = std::min(e_min, e), e_max = std::max(e_max, e);
              e_integral += e * values.JxW(q);
            }
        }
    e_min                = Utilities::MPI::min(e_min, comm);
    e_max                = Utilities::MPI::max(e_max, comm);
    const double e_mean  = Utilities::MPI::sum(e_integral, comm) / Utilities::MPI::sum(volume, comm);
    const double e_range = std::max(e_max - e_mean, e_mean - e_min);

    std::vector<double> nu(triangulation.n_active_cells(), 0.0);
    CellState<dim, Vector, BlockVector> state(fe, stokes_dofs, quadrature,
                                              update_values | update_gradients | update_JxW_values);
    const std::vector<double>         &c_old = state.c_old;
    const std::vector<Tensor<1, dim>> &u     = state.u;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          state.reinit(cell, current_, previous_, stokes_solution);
          state.values.get_function_gradients(current_, grad_now);
          state.values.get_function_gradients(previous_, grad_old);
          double u_max = 0, residual = 0;
          for (unsigned int q = 0; q < n_q; ++q)
            {
              u_max = std::max(u_max, u[q].norm());
              if (dt_previous > 0)
                {
                  // Entropy residual at the midpoint of the last step:
                  // (c̄ − c_m)(∂c/∂t + u·∇c̄).
                  const double         c_bar    = 0.5 * (state.c_now[q] + c_old[q]);
                  const Tensor<1, dim> grad_bar = 0.5 * (grad_now[q] + grad_old[q]);
                  const double         dcdt     = (state.c_now[q] - c_old[q]) / dt_previous;
                  residual = std::max(residual, std::abs((c_bar - c_mean) * (dcdt + u[q] * grad_bar)));
                }
            }
          const double h      = cell->minimum_vertex_distance();
          const double nu_max = settings.entropy_beta * h * u_max;
          const double nu_e   = (dt_previous > 0 && e_range > 0) ?
                                  settings.entropy_c_R * h * h * residual / e_range :
                                  nu_max;
          nu[cell->active_cell_index()] = std::min(nu_max, nu_e);
        }
    return nu;
  }

  template <int dim>
  unsigned int PhaseField<dim>::advance(const DoFHandler<dim> &stokes_dofs,
                                        const BlockVector     &stokes_solution,
                                        const double           dt,
                                        const double           dt_previous)
  {
    const double omega = dt_previous > 0 ? dt / dt_previous : 0.0;
    const double alpha = (1 + 2 * omega) / (1 + omega), beta = 1 + omega, gamma = omega * omega / (1 + omega);
    const std::vector<double> nu = entropy_viscosity(stokes_dofs, stokes_solution, dt_previous);

    matrix = 0;
    rhs    = 0;
    const QGauss<dim>                quadrature(3); // u is Q2: exact for φ u·∇ψ on affine cells
    CellState<dim, Vector, BlockVector> state(fe, stokes_dofs, quadrature,
                                              update_values | update_gradients | update_JxW_values);
    const FEValues<dim>               &values = state.values;
    const std::vector<double>         &c_now = state.c_now, &c_old = state.c_old;
    const std::vector<Tensor<1, dim>> &u     = state.u;
    const unsigned int                 n_q = quadrature.size(), n = fe.n_dofs_per_cell();
    FullMatrix<double>                 local(n, n);
    dealii::Vector<double>             local_rhs(n);
    std::vector<types::global_dof_index> indices(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          state.reinit(cell, current_, previous_, stokes_solution);
          const double nu_K = nu[cell->active_cell_index()];
          local             = 0;
          local_rhs         = 0;
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const double history = (beta * c_now[q] - (omega > 0 ? gamma * c_old[q] : 0.0)) / dt;
              for (unsigned int i = 0; i < n; ++i)
                {
                  const double phi_i = values.shape_value(i, q);
                  for (unsigned int j = 0; j < n; ++j)
                    local(i, j) += (alpha / dt * phi_i * values.shape_value(j, q) +
                                    phi_i * (u[q] * values.shape_grad(j, q)) +
                                    nu_K * (values.shape_grad(i, q) * values.shape_grad(j, q))) *
                                   values.JxW(q);
                  local_rhs(i) += phi_i * history * values.JxW(q);
                }
            }
          cell->get_dof_indices(indices);
          constraints.distribute_local_to_global(local, local_rhs, indices, matrix, rhs);
        }
    matrix.compress(VectorOperation::add);
    rhs.compress(VectorOperation::add);

    TrilinosWrappers::PreconditionILU ilu;
    ilu.initialize(matrix);
    SolverControl control(1000, settings.solver_tolerance * rhs.l2_norm() + 1e-300);
    SolverGMRES<Vector> gmres(control, SolverGMRES<Vector>::AdditionalData(100));
    solution = current_; // a good start
    try
      {
        gmres.solve(matrix, solution, rhs, ilu);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        std::ostringstream m;
        m << "phase field (GMRES): no convergence after " << e.last_step << " iterations, residual "
          << e.last_residual << " (dt = " << dt << " s)";
        throw NumericalFailure(m.str());
      }
    constraints.distribute(solution);
    if (!std::isfinite(solution.l2_norm()))
      throw NumericalFailure("phase field: non-finite values after the advection step (dt = " + std::to_string(dt) +
                             " s)");
    previous_     = current_;
    current_      = solution;
    extrapolated_ = current_;
    return control.last_step();
  }

  template <int dim>
  PhaseMeasures PhaseField<dim>::measures() const
  {
    const QGauss<dim>   quadrature(2);
    FEValues<dim>       values(fe, quadrature, update_values | update_JxW_values);
    std::vector<double> c(quadrature.size());
    double              heavy = 0, light = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(current_, c);
          for (unsigned int q = 0; q < c.size(); ++q)
            heavy += c[q] * values.JxW(q), light += (1 - c[q]) * values.JxW(q);
        }
    PhaseMeasures m;
    m.volume_heavy = Utilities::MPI::sum(heavy, comm);
    m.volume_light = Utilities::MPI::sum(light, comm);
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const auto i : owned)
      lo = std::min(lo, current_[i]), hi = std::max(hi, current_[i]);
    m.minimum = Utilities::MPI::min(lo, comm);
    m.maximum = Utilities::MPI::max(hi, comm);
    return m;
  }

  template <int dim>
  void PhaseField<dim>::values_on_cell(const typename Triangulation<dim>::cell_iterator &cell,
                                       const FEValues<dim>                              &stokes_values,
                                       std::vector<double>                              &out) const
  {
    const Quadrature<dim> &q = stokes_values.get_quadrature();
    if (!cached_values || !(cached_values->get_quadrature() == q))
      cached_values = std::make_unique<FEValues<dim>>(fe, q, update_values);
    cached_values->reinit(on(dof_handler, cell));
    out.resize(q.size());
    cached_values->get_function_values(extrapolated_, out);
  }

  template <int dim>
  double PhaseField<dim>::value_at(const typename Triangulation<dim>::cell_iterator &cell,
                                   const Point<dim>                                 &unit_point) const
  {
    dealii::Vector<double> local(fe.n_dofs_per_cell());
    on(dof_handler, cell)->get_dof_values(current_, local);
    double v = 0;
    for (unsigned int i = 0; i < local.size(); ++i)
      v += local[i] * fe.shape_value(i, unit_point);
    return v;
  }

  template <int dim>
  double PhaseField<dim>::variation_on_cell(const typename Triangulation<dim>::cell_iterator &cell) const
  {
    dealii::Vector<double> local(fe.n_dofs_per_cell());
    on(dof_handler, cell)->get_dof_values(current_, local);
    double lo = local[0], hi = local[0];
    for (unsigned int i = 1; i < local.size(); ++i)
      lo = std::min(lo, local[i]), hi = std::max(hi, local[i]);
    return hi - lo;
  }

  template class PhaseField<2>;
  template class PhaseField<3>;
} // namespace granular::continuum
