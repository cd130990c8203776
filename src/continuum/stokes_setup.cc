// StokesProblem: construction, mesh and degrees of freedom (deal.II
// step-55's setup_system, plus the periodicity of step-45).
#include "stokes_data.h"

#include <granular/continuum/gmsh_file.h>
#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/numerics/vector_tools.h>

#include <fstream>

namespace granular::continuum
{
  using namespace dealii;

  template <int dim>
  StokesProblem<dim>::Data::Data(MPI_Comm                                  comm,
                                 const BoxGeometry                        &geometry,
                                 const BoundaryConditions                 &bcs,
                                 std::shared_ptr<const MaterialModel<dim>> material,
                                 const StokesParameters                     &settings)
    : comm(comm)
    , geometry(geometry)
    , bcs(bcs)
    , material(std::move(material))
    , settings(settings)
    , pcout(std::cout, false)
    , triangulation(comm)
    , fe(FE_Q<dim>(2), dim, FE_Q<dim>(1), 1)
    , dof_handler(triangulation)
  {
    geometry.validate(dim);
    validate_boundary_conditions(bcs, dim);
    settings.validate();
    if (!this->material)
      throw InputError("StokesProblem: no material model given");
    for (const auto &[id, bc] : bcs)
      if (bc.kind == BoundaryKind::traction_free)
        pressure_fixed_by_boundary = true;
  }

  namespace
  {
    /// Reads a Gmsh coarse mesh and checks it against the box it stands
    /// for: same bounding box, boundary ids 0..2dim-1 only, each on its face.
    template <int dim>
    void read_box_mesh(Triangulation<dim> &triangulation, const BoxGeometry &geometry)
    {
      const std::string &file = geometry.mesh_file;
      check_gmsh_file(file, dim); // read_msh crashes or hangs on some broken files
      std::ifstream      in(file);
      if (!in)
        throw InputError("mesh file '" + file + "' cannot be opened");
      GridIn<dim> grid_in;
      grid_in.attach_triangulation(triangulation);
      try
        {
          grid_in.read_msh(in);
        }
      catch (const std::exception &e)
        {
          throw InputError("mesh file '" + file + "' is not a readable Gmsh 2.2 mesh: " + e.what());
        }
      const double scale = std::max(1e-300, GridTools::diameter(triangulation));
      const auto   bbox  = GridTools::compute_bounding_box(triangulation).get_boundary_points();
      for (unsigned int k = 0; k < dim; ++k)
        if (std::abs(bbox.first[k] - geometry.lower[k]) > 1e-9 * scale ||
            std::abs(bbox.second[k] - geometry.upper[k]) > 1e-9 * scale)
          throw InputError("mesh file '" + file + "' spans [" + std::to_string(bbox.first[k]) + ", " +
                           std::to_string(bbox.second[k]) + "] along axis " + std::to_string(k) +
                           ", the box geometry [" + std::to_string(geometry.lower[k]) + ", " +
                           std::to_string(geometry.upper[k]) + "]");
      for (const auto &face : triangulation.active_face_iterators())
        if (face->at_boundary())
          {
            const types::boundary_id id = face->boundary_id();
            const unsigned int       k  = id / 2;
            const double             on = id % 2 ? geometry.upper[k] : geometry.lower[k];
            if (id >= 2 * dim || std::abs(face->center()[k] - on) > 1e-9 * scale)
              throw InputError("mesh file '" + file + "': a boundary face at " +
                               std::to_string(face->center()[0]) + ", " + std::to_string(face->center()[1]) +
                               " has id " + std::to_string(id) + "; ids 0.." + std::to_string(2 * dim - 1) +
                               " must tag the box faces x_k = lower (2k) and upper (2k+1)");
          }
    }
  } // namespace

  template <int dim>
  void StokesProblem<dim>::Data::make_grid(const bool refine)
  {
    if (!geometry.mesh_file.empty())
      read_box_mesh(triangulation, geometry);
    else
      {
        Point<dim>                lo, hi;
        std::vector<unsigned int> reps(dim);
        for (unsigned int k = 0; k < dim; ++k)
          {
            lo[k]   = geometry.lower[k];
            hi[k]   = geometry.upper[k];
            reps[k] = geometry.repetitions[k];
          }
        GridGenerator::subdivided_hyper_rectangle(triangulation, reps, lo, hi, /*colorize=*/true);
      }

    // Periodicity must be known to p4est before refinement so that the
    // periodic neighbours of refined cells are found.
    std::vector<GridTools::PeriodicFacePair<typename Triangulation<dim>::cell_iterator>> pairs;
    for (unsigned int k = 0; k < dim; ++k)
      if (bcs.at(2 * k).kind == BoundaryKind::periodic)
        GridTools::collect_periodic_faces(triangulation, 2 * k, 2 * k + 1, k, pairs);
    if (!pairs.empty())
      triangulation.add_periodicity(pairs);
    if (refine)
      triangulation.refine_global(geometry.global_refinements);
  }

  template <int dim>
  void StokesProblem<dim>::Data::make_constraints(AffineConstraints<double> &constraints,
                                                  bool                       homogeneous) const
  {
    const FEValuesExtractors::Vector velocities(0);
    constraints.clear();
    constraints.reinit(locally_relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);

    // Dirichlet parts first, periodicity after (the order of step-45):
    // periodic constraints skip dofs that a wall already fixes.
    for (const auto &[id, bc] : bcs)
      {
        Vector<double> value(dim + 1);
        ComponentMask  mask = fe.component_mask(velocities);
        switch (bc.kind)
          {
            case BoundaryKind::no_slip:
              break;
            case BoundaryKind::velocity:
              if (!homogeneous)
                for (unsigned int k = 0; k < dim; ++k)
                  value[k] = bc.velocity[k];
              break;
            case BoundaryKind::free_slip:
              {
                // On a box face the normal is the axis id/2.
                std::vector<bool> m(dim + 1, false);
                m[id / 2] = true;
                mask      = ComponentMask(m);
                break;
              }
            default:
              continue;
          }
        VectorTools::interpolate_boundary_values(
          dof_handler, id, Functions::ConstantFunction<dim>(value), constraints, mask);
      }
    for (unsigned int k = 0; k < dim; ++k)
      if (bcs.at(2 * k).kind == BoundaryKind::periodic)
        DoFTools::make_periodicity_constraints(dof_handler, 2 * k, 2 * k + 1, k, constraints);
    constraints.close();
  }

  template <int dim>
  void StokesProblem<dim>::Data::setup_dofs()
  {
    dof_handler.distribute_dofs(fe);
    // Velocity components first, then pressure: the 2×2 block structure.
    std::vector<unsigned int> block_component(dim + 1, 0);
    block_component[dim] = 1;
    DoFRenumbering::component_wise(dof_handler, block_component);

    const std::vector<types::global_dof_index> dofs_per_block =
      DoFTools::count_dofs_per_fe_block(dof_handler, block_component);
    const types::global_dof_index n_u = dofs_per_block[0], n_p = dofs_per_block[1];

    const IndexSet &owned = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant_dofs);
    owned_partitioning    = {owned.get_view(0, n_u), owned.get_view(n_u, n_u + n_p)};
    relevant_partitioning = {locally_relevant_dofs.get_view(0, n_u),
                             locally_relevant_dofs.get_view(n_u, n_u + n_p)};

    make_constraints(nonzero_constraints, false);
    make_constraints(zero_constraints, true);

    // Newton couples every block except pressure–pressure; the
    // preconditioner matrix holds the pressure mass matrix and, for a
    // Picard velocity preconditioner, the velocity–velocity block.
    enum class Blocks { system, pressure, preconditioner };
    auto make_matrix = [&](Blocks blocks, TrilinosWrappers::BlockSparseMatrix &matrix) {
      Table<2, DoFTools::Coupling> coupling(dim + 1, dim + 1);
      for (unsigned int c = 0; c < dim + 1; ++c)
        for (unsigned int e = 0; e < dim + 1; ++e)
          {
            const bool pp = c == dim && e == dim, uu = c < dim && e < dim;
            const bool on = blocks == Blocks::system   ? !pp :
                            blocks == Blocks::pressure ? pp :
                                                         pp || (uu && settings.picard_velocity_preconditioner);
            coupling[c][e] = on ? DoFTools::always : DoFTools::none;
          }
      BlockDynamicSparsityPattern dsp(relevant_partitioning);
      DoFTools::make_sparsity_pattern(dof_handler, coupling, dsp, zero_constraints, false);
      SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, locally_relevant_dofs);
      matrix.reinit(owned_partitioning, dsp, comm);
    };
    make_matrix(Blocks::system, system_matrix);
    make_matrix(Blocks::preconditioner, preconditioner_matrix);
    make_matrix(Blocks::pressure, schur_laplacian);
    schur_laplacian_assembled = false;

    solution.reinit(owned_partitioning, relevant_partitioning, comm);
    system_rhs.reinit(owned_partitioning, comm);
    update.reinit(owned_partitioning, comm);
  }

  template <int dim>
  void StokesProblem<dim>::Data::normalise_pressure(BlockVector &owned) const
  {
    if (pressure_fixed_by_boundary)
      return;
    BlockVector ghosted(owned_partitioning, relevant_partitioning, comm);
    ghosted = owned;
    double mean = 0;
    if (pressure_reference_boundary < 0)
      mean = VectorTools::compute_mean_value(dof_handler, QGauss<dim>(2), ghosted, dim);
    else
      {
        // The mean of p over the reference boundary.
        const QGauss<dim - 1>            quadrature(2);
        FEFaceValues<dim>                face_values(fe, quadrature, update_values | update_JxW_values);
        const FEValuesExtractors::Scalar pressure(dim);
        std::vector<double>              p(quadrature.size());
        double                           integral = 0, area = 0;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const auto f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  cell->face(f)->boundary_id() == types::boundary_id(pressure_reference_boundary))
                {
                  face_values.reinit(cell, f);
                  face_values[pressure].get_function_values(ghosted, p);
                  for (unsigned int q = 0; q < p.size(); ++q)
                    integral += p[q] * face_values.JxW(q), area += face_values.JxW(q);
                }
        area = Utilities::MPI::sum(area, comm);
        mean = area > 0 ? Utilities::MPI::sum(integral, comm) / area : 0.0;
      }
    // Q1 nodal values: adding a constant to every pressure dof shifts p by
    // that constant and keeps hanging/periodic constraints satisfied.
    owned.block(1).add(-mean);
  }

  template <int dim>
  StokesProblem<dim>::StokesProblem(MPI_Comm                                  comm,
                                    const BoxGeometry                        &geometry,
                                    const BoundaryConditions                 &boundary_conditions,
                                    std::shared_ptr<const MaterialModel<dim>> material,
                                    const StokesParameters                     &settings)
    : d(std::make_unique<Data>(comm, geometry, boundary_conditions, std::move(material), settings))
  {}

  template <int dim>
  StokesProblem<dim>::~StokesProblem() = default;

  template <int dim>
  void StokesProblem<dim>::setup_system()
  {
    d->make_grid();
    d->setup_dofs();
  }

  template <int dim>
  void StokesProblem<dim>::refine_where(const std::function<bool(const Point<dim> &)> &flag)
  {
    for (const auto &cell : d->triangulation.active_cell_iterators())
      if (cell->is_locally_owned() && flag(cell->center()))
        cell->set_refine_flag();
    // The current solution goes along (step-40/step-32 pattern): it is the
    // state a transient run continues from, and a good Newton start.
    d->triangulation.prepare_coarsening_and_refinement();
    parallel::distributed::SolutionTransfer<dim, typename Data::BlockVector> transfer(d->dof_handler);
    transfer.prepare_for_coarsening_and_refinement(d->solution);
    d->triangulation.execute_coarsening_and_refinement();
    d->setup_dofs();
    typename Data::BlockVector owned(d->owned_partitioning, d->comm);
    transfer.interpolate(owned);
    // New hanging nodes: make the field conforming (and the BC values exact).
    d->nonzero_constraints.distribute(owned);
    d->solution = owned;
  }

  template <int dim>
  SolveReport StokesProblem<dim>::run()
  {
    setup_system();
    return solve();
  }

  template <int dim>
  unsigned long StokesProblem<dim>::n_dofs() const
  {
    return d->dof_handler.n_dofs();
  }

  template <int dim>
  double StokesProblem<dim>::min_cell_size() const
  {
    double h = std::numeric_limits<double>::max();
    for (const auto &cell : d->triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        h = std::min(h, cell->minimum_vertex_distance());
    return Utilities::MPI::min(h, d->comm);
  }

  template class StokesProblem<2>;
  template class StokesProblem<3>;
} // namespace granular::continuum
