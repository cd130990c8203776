// The Darcy gas through the two-phase bed (darcy_gas.h): Q1 pressure with
// cellwise resistance, Picard on the Koch–Hill slip, CG + AMG.
#include <granular/continuum/darcy_gas.h>
#include <granular/core/errors.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <utility>
#include <cmath>
#include <sstream>

namespace granular::continuum
{
  void DarcyGasParameters::declare_solver_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.enter_subsection("Gas solver");
    prm.declare_entry("Tolerance", "1e-9", Double(1e-15, 1e-2),
                      "[-] Gas flow = darcy: the Picard iteration on the slip (the resistance depends on |q|) "
                      "stops when p' changes by less than this, relative to its size.");
    prm.declare_entry("Maximum iterations", "50", Integer(1, 10000),
                      "[-] Gas flow = darcy: Picard iterations before the solve is declared failed (exit 3, the "
                      "last good output kept). A noisy bed takes ~12, a layered one 2.");
    prm.leave_subsection();
  }

  void DarcyGasParameters::parse_solver_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Gas solver");
    tolerance      = prm.get_double("Tolerance");
    max_iterations = prm.get_integer("Maximum iterations");
    prm.leave_subsection();
  }

  using namespace dealii;

  template <int dim>
  struct DarcyGas<dim>::Data
  {
    using Vector = TrilinosWrappers::MPI::Vector;

    Data(const parallel::distributed::Triangulation<dim> &tria, const std::vector<bool> &periodic,
         const DarcyGasParameters &p)
      : tria(tria), periodic(periodic), prm(p), dofs(tria), fe(1), quadrature(2)
    {
      // Any refinement or repartitioning invalidates the DoFs and the slip.
      changed = tria.signals.any_change.connect([this] { mesh_changed = true; });
    }
    ~Data() { changed.disconnect(); }

    typename DoFHandler<dim>::active_cell_iterator on_dofs(const CellIterator &cell) const
    {
      return typename DoFHandler<dim>::active_cell_iterator(&tria, cell->level(), cell->index(), &dofs);
    }

    /// r = c r_H + (1 − c) r_L at one point is A + B |q|: the slip of each
    /// medium is |q|/ε_i, so r_i = φ_i a_i/ε_i² + φ_i b_i |q|/ε_i³.
    std::pair<double, double> resistance_coefficients(double c) const
    {
      c = std::clamp(c, 0.0, 1.0);
      const auto coefficients = [](const DarcyGasMedium &m) {
        const double eps = 1 - m.solid_fraction;
        return std::pair{m.solid_fraction * m.drag_a / (eps * eps), m.solid_fraction * m.drag_b / (eps * eps * eps)};
      };
      const auto [a_H, b_H] = coefficients(prm.heavy);
      const auto [a_L, b_L] = coefficients(prm.light);
      return {c * a_H + (1 - c) * a_L, c * b_H + (1 - c) * b_L};
    }
    double resistance(double c, double flux) const
    {
      const auto [A, B] = resistance_coefficients(c);
      return A + B * flux;
    }

    double solid_fraction(double c) const
    {
      c = std::clamp(c, 0.0, 1.0);
      return c * prm.heavy.solid_fraction + (1 - c) * prm.light.solid_fraction;
    }

    void setup_system();
    /// Assembles with the cells' current |q|; returns nothing, fills matrix, rhs.
    void assemble(const CompositionAt &c);
    unsigned int solve_linear(bool new_preconditioner);
    /// |q| at each owned cell's centre from the current p'; returns max relative change of p'.
    void update_flux();

    const parallel::distributed::Triangulation<dim> &tria;
    std::vector<bool>                                periodic;
    DarcyGasParameters                               prm;
    DoFHandler<dim>                                  dofs;
    FE_Q<dim>                                        fe;
    QGauss<dim>                                      quadrature;
    boost::signals2::connection                      changed;
    bool                                             mesh_changed = true;

    IndexSet                       owned, relevant;
    AffineConstraints<double>      constraints;
    TrilinosWrappers::SparseMatrix matrix;
    TrilinosWrappers::PreconditionAMG amg;
    Vector                         rhs, solution, ghosted;
    std::vector<double>            cell_flux;       ///< |q| per active cell index [m/s]
    std::vector<double>            cell_resistance; ///< r per active cell index [kg/(m^3 s)]
    std::vector<double>            cell_a, cell_b;  ///< r = a + b |q| of each cell
    double                         z_bottom = 0, z_top = 0;
    unsigned int                   iterations = 0;
    double                         floor_pressure = 0; ///< of the last solve [Pa]
    double                         measure_floor_pressure() const;
  };

  template <int dim>
  void DarcyGas<dim>::Data::setup_system()
  {
    dofs.distribute_dofs(fe);
    owned = dofs.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);

    // The floor and the top of the box, from the mesh itself.
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int v : cell->vertex_indices())
          lo = std::min(lo, cell->vertex(v)[dim - 1]), hi = std::max(hi, cell->vertex(v)[dim - 1]);
    z_bottom = Utilities::MPI::min(lo, tria.get_communicator());
    z_top    = Utilities::MPI::max(hi, tria.get_communicator());

    constraints.clear();
    constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dofs, constraints);
    for (unsigned int k = 0; k < dim; ++k)
      if (k < periodic.size() && periodic[k])
        DoFTools::make_periodicity_constraints(dofs, 2 * k, 2 * k + 1, k, constraints);
    // p = 0 at the top: p' = ρ_f g z_top there.
    VectorTools::interpolate_boundary_values(dofs, types::boundary_id(2 * dim - 1),
                                             Functions::ConstantFunction<dim>(prm.gas_density * prm.gravity * z_top),
                                             constraints);
    constraints.close();

    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_sparsity_pattern(dofs, dsp, constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned, tria.get_communicator(), relevant);
    matrix.reinit(owned, owned, dsp, tria.get_communicator());
    rhs.reinit(owned, tria.get_communicator());
    solution.reinit(owned, tria.get_communicator());
    ghosted.reinit(owned, relevant, tria.get_communicator());
    cell_flux.assign(tria.n_active_cells(), prm.superficial_velocity);
    cell_resistance.assign(tria.n_active_cells(), 0.0);
    cell_a.assign(tria.n_active_cells(), 0.0);
    cell_b.assign(tria.n_active_cells(), 0.0);
    mesh_changed = false;
  }

  template <int dim>
  void DarcyGas<dim>::Data::assemble(const CompositionAt &c)
  {
    matrix = 0;
    rhs    = 0;
    FEValues<dim>     values(fe, quadrature, update_values | update_gradients | update_JxW_values |
                                               update_quadrature_points);
    const QGauss<dim - 1> face_quadrature(2);
    FEFaceValues<dim> face_values(fe, face_quadrature, update_values | update_JxW_values);
    const unsigned int n = fe.n_dofs_per_cell();
    FullMatrix<double> local_matrix(n, n);
    dealii::Vector<double> local_rhs(n);
    std::vector<types::global_dof_index> indices(n);
    std::vector<double> phase(quadrature.size());

    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          c(cell, values, phase);
          // One resistance per cell: its mean over the cell's points, so that
          // each cell is one Darcy element (exact for a layered bed).
          double A = 0, B = 0, volume = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const auto [a, b] = resistance_coefficients(phase[q]);
              A += a * values.JxW(q), B += b * values.JxW(q), volume += values.JxW(q);
            }
          const unsigned int index = cell->active_cell_index();
          cell_a[index] = A / volume, cell_b[index] = B / volume;
          const double r = cell_a[index] + cell_b[index] * cell_flux[index];
          cell_resistance[index] = r;
          if (!(r > 0) || !std::isfinite(r))
            throw NumericalFailure("Darcy gas: the resistance of a cell is " + std::to_string(r) +
                                   " (it needs both media's Koch-Hill drag > 0)");
          const double k = 1 / r;
          local_matrix   = 0;
          local_rhs      = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int j = 0; j < n; ++j)
                local_matrix(i, j) += k * values.shape_grad(i, q) * values.shape_grad(j, q) * values.JxW(q);
          // The floor: the gas enters at U (k ∇p'·n = U with n = −e_up).
          for (const auto f : cell->face_indices())
            if (cell->at_boundary(f) && cell->face(f)->boundary_id() == types::boundary_id(2 * (dim - 1)))
              {
                face_values.reinit(cell, f);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  for (unsigned int i = 0; i < n; ++i)
                    local_rhs(i) += prm.superficial_velocity * face_values.shape_value(i, q) * face_values.JxW(q);
              }
          cell->get_dof_indices(indices);
          constraints.distribute_local_to_global(local_matrix, local_rhs, indices, matrix, rhs);
        }
    matrix.compress(VectorOperation::add);
    rhs.compress(VectorOperation::add);
  }

  template <int dim>
  unsigned int DarcyGas<dim>::Data::solve_linear(const bool new_preconditioner)
  {
    // The Picard iterations change k by little: one AMG hierarchy per solve.
    if (new_preconditioner)
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic = true;
        amg.initialize(matrix, data);
      }
    SolverControl control(1000, 1e-12 * rhs.l2_norm() + 1e-300);
    SolverCG<Vector> cg(control);
    try
      {
        cg.solve(matrix, solution, rhs, amg);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        std::ostringstream m;
        m << "Darcy gas: CG did not converge in " << e.last_step << " iterations (residual " << e.last_residual
          << ", target " << control.tolerance() << ")";
        throw NumericalFailure(m.str());
      }
    constraints.distribute(solution);
    ghosted = solution;
    return control.last_step();
  }

  template <int dim>
  void DarcyGas<dim>::Data::update_flux()
  {
    const QMidpoint<dim> centre;
    FEValues<dim>        values(fe, centre, update_gradients);
    std::vector<Tensor<1, dim>> gradient(1);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_gradients(ghosted, gradient);
          // The cell's own Forchheimer law (a + b|q|)|q| = |∇p'| solved for
          // |q| (a Picard step |q| = |∇p'|/r converges at ~0.6 per step when
          // the gas crosses between columns; this in a few).
          const unsigned int i = cell->active_cell_index();
          const double       G = gradient[0].norm(), a = cell_a[i], b = cell_b[i];
          cell_flux[i] = b > 0 ? 2 * G / (a + std::sqrt(a * a + 4 * b * G)) : G / a;
        }
  }

  template <int dim>
  DarcyGas<dim>::DarcyGas(const parallel::distributed::Triangulation<dim> &tria, const std::vector<bool> &periodic,
                          const DarcyGasParameters &parameters)
    : d(std::make_unique<Data>(tria, periodic, parameters))
  {
    if (!(parameters.superficial_velocity >= 0) || !(parameters.heavy.solid_fraction > 0) ||
        !(parameters.heavy.solid_fraction < 1) || !(parameters.light.solid_fraction > 0) ||
        !(parameters.light.solid_fraction < 1))
      throw InputError("Darcy gas: needs U >= 0 and both solid fractions in (0, 1)");
  }

  template <int dim>
  DarcyGas<dim>::~DarcyGas() = default;

  template <int dim>
  unsigned int DarcyGas<dim>::solve(const CompositionAt &c)
  {
    if (d->mesh_changed)
      d->setup_system();
    // Each solve starts from the column slip |q| = U and CG from zero, so
    // that the result depends on the phase only (a resumed run repeats it
    // bit for bit).
    std::fill(d->cell_flux.begin(), d->cell_flux.end(), d->prm.superficial_velocity);
    d->solution = 0;
    typename Data::Vector previous(d->owned, d->tria.get_communicator());
    // Without the Re term the first solve is exact.
    const bool linear = d->prm.heavy.drag_b == 0 && d->prm.light.drag_b == 0;
    double relative_change = 0;
    for (d->iterations = 1; d->iterations <= d->prm.max_iterations; ++d->iterations)
      {
        previous = d->solution;
        d->assemble(c);
        d->solution = 0;
        d->solve_linear(d->iterations == 1);
        d->update_flux();
        previous -= d->solution;
        const double change = previous.linfty_norm(), size = d->solution.linfty_norm();
        if (!std::isfinite(size))
          throw NumericalFailure("Darcy gas: the gas pressure is not finite");
        relative_change = change / std::max(size, 1e-300);

        if (linear || (d->iterations > 1 && change <= d->prm.tolerance * std::max(size, 1e-300)))
          {
            d->floor_pressure = d->measure_floor_pressure();
            return d->iterations;
          }
      }
    std::ostringstream m;
    m << "Darcy gas: the Picard iteration on the slip did not converge in " << d->prm.max_iterations
      << " iterations (last relative change of p' " << relative_change << " > Gas solver/Tolerance = "
      << d->prm.tolerance << ")";
    throw NumericalFailure(m.str());
  }

  template <int dim>
  void DarcyGas<dim>::force_on_cell(const CellIterator &cell, const FEValues<dim> &values, const CompositionAt &c,
                                    std::vector<Tensor<1, dim>> &out) const
  {
    const Quadrature<dim> &q = values.get_quadrature();
    FEValues<dim>          own(d->fe, q, update_gradients);
    own.reinit(d->on_dofs(cell));
    std::vector<Tensor<1, dim>> gradient(q.size());
    own.get_function_gradients(d->ghosted, gradient);
    std::vector<double> phase(q.size());
    c(cell, values, phase);
    out.resize(q.size());
    // Darcy's law at each point with the cell's flux q = −∇p'/r_cell:
    // −∇p' = r(c) q, so the force follows the phase inside the cell as the
    // column gas' does (a layered bed gets exactly the column force), and a
    // cellwise constant force jump, which the Stokes pressure cannot
    // balance, is avoided.
    const unsigned int i = cell->active_cell_index();
    for (unsigned int k = 0; k < q.size(); ++k)
      {
        out[k] = -gradient[k] * (d->resistance(phase[k], d->cell_flux[i]) / d->cell_resistance[i]);
        out[k][dim - 1] += d->solid_fraction(phase[k]) * d->prm.gas_density * d->prm.gravity;
      }
  }

  template <int dim>
  double DarcyGas<dim>::floor_pressure() const
  {
    return d->floor_pressure;
  }

  template <int dim>
  double DarcyGas<dim>::Data::measure_floor_pressure() const
  {
    const QGauss<dim - 1> face_quadrature(2);
    FEFaceValues<dim>     values(fe, face_quadrature, update_values | update_JxW_values);
    std::vector<double>   p(face_quadrature.size());
    double                integral = 0, area = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto f : cell->face_indices())
          if (cell->at_boundary(f) && cell->face(f)->boundary_id() == types::boundary_id(2 * (dim - 1)))
            {
              values.reinit(cell, f);
              values.get_function_values(ghosted, p);
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                integral += (p[q] - prm.gas_density * prm.gravity * z_bottom) * values.JxW(q),
                  area += values.JxW(q);
            }
    const MPI_Comm comm = tria.get_communicator();
    return Utilities::MPI::sum(integral, comm) / Utilities::MPI::sum(area, comm);
  }

  template <int dim>
  double DarcyGas<dim>::maximum_lateral_flux_ratio() const
  {
    const QMidpoint<dim> centre;
    FEValues<dim>        values(d->fe, centre, update_gradients);
    std::vector<Tensor<1, dim>> gradient(1);
    double                      m = 0;
    for (const auto &cell : d->dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_gradients(d->ghosted, gradient);
          for (unsigned int k = 0; k + 1 < dim; ++k)
            m = std::max(m, std::abs(gradient[0][k]) / d->cell_resistance[cell->active_cell_index()]);
        }
    return Utilities::MPI::max(m, d->tria.get_communicator()) / std::max(d->prm.superficial_velocity, 1e-300);
  }

  template <int dim>
  double DarcyGas<dim>::outflow() const
  {
    const QGauss<dim - 1>       face_quadrature(2);
    FEFaceValues<dim>           values(d->fe, face_quadrature, update_gradients | update_JxW_values);
    std::vector<Tensor<1, dim>> gradient(face_quadrature.size());
    double                      out = 0;
    for (const auto &cell : d->dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto f : cell->face_indices())
          if (cell->at_boundary(f) && cell->face(f)->boundary_id() == types::boundary_id(2 * dim - 1))
            {
              values.reinit(cell, f);
              values.get_function_gradients(d->ghosted, gradient);
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                out += -gradient[q][dim - 1] / d->cell_resistance[cell->active_cell_index()] * values.JxW(q);
            }
    return Utilities::MPI::sum(out, d->tria.get_communicator());
  }

  template class DarcyGas<2>;
  template class DarcyGas<3>;
} // namespace granular::continuum
