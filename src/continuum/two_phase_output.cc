// TwoPhaseFlow: what leaves the solver — the phase and the pressure sampled
// where the interface analysis wants them, and ParaView files. Each rank
// evaluates the points inside its own cells; sums and counts are reduced so
// every rank gets the same numbers (a point on a shared face is averaged
// over the cells that hold it: the fields are continuous there).
#include "two_phase_flow_data.h"

#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/numerics/data_out.h>

#include <cmath>

namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    /// The point of the vertical mid-plane at (x, z): z is the last axis,
    /// a 3D point sits at mid-depth of axis 1.
    template <int dim>
    Point<dim> plane_point(const BoxGeometry &g, double x, double z)
    {
      Point<dim> p;
      p[0]       = std::clamp(x, g.lower[0], g.upper[0]);
      p[dim - 1] = std::clamp(z, g.lower[dim - 1], g.upper[dim - 1]);
      if (dim == 3)
        p[1] = 0.5 * (g.lower[1] + g.upper[1]);
      return p;
    }

    /// Calls f(cell, index, unit point) for every point inside a locally
    /// owned cell; points come from `candidates(cell)` (indices into pts).
    template <int dim, class Cells, class Candidates, class F>
    void for_points_in_owned_cells(const Cells &cells, const std::vector<Point<dim>> &pts,
                                   const Candidates &candidates, const F &f)
    {
      const MappingQ1<dim> mapping;
      for (const auto &cell : cells)
        if (cell->is_locally_owned())
          for (const std::size_t i : candidates(cell))
            if (cell->point_inside(pts[i]))
              {
                const Point<dim> unit = GeometryInfo<dim>::project_to_unit_cell(
                  mapping.transform_real_to_unit_cell(cell, pts[i]));
                f(cell, i, unit);
              }
    }
  } // namespace

  template <int dim>
  std::vector<double> TwoPhaseFlow<dim>::sample_phase(const unsigned int nx, const unsigned int nz) const
  {
    const auto        &P = *d->problem.d;
    const BoxGeometry &g = d->geometry;
    const double       x0 = g.lower[0], dx = (g.upper[0] - g.lower[0]) / nx;
    const double       z0 = g.lower[dim - 1], dz = (g.upper[dim - 1] - g.lower[dim - 1]) / nz;
    std::vector<Point<dim>> pts(std::size_t(nx) * nz);
    for (unsigned int j = 0; j < nz; ++j)
      for (unsigned int i = 0; i < nx; ++i)
        pts[std::size_t(j) * nx + i] = plane_point<dim>(g, x0 + (i + 0.5) * dx, z0 + (j + 0.5) * dz);
    // The grid points inside a cell's bounding box, from the index ranges.
    const auto candidates = [&](const auto &cell) {
      const BoundingBox<dim> box = cell->bounding_box();
      const auto            &lo = box.get_boundary_points().first, &hi = box.get_boundary_points().second;
      std::vector<std::size_t> out;
      if (dim == 3 && (pts[0][1] < lo[1] - 1e-12 * dz || pts[0][1] > hi[1] + 1e-12 * dz))
        return out;
      const int i0 = std::max(0, int(std::floor((lo[0] - x0) / dx - 0.5)));
      const int i1 = std::min(int(nx) - 1, int(std::ceil((hi[0] - x0) / dx - 0.5)));
      const int j0 = std::max(0, int(std::floor((lo[dim - 1] - z0) / dz - 0.5)));
      const int j1 = std::min(int(nz) - 1, int(std::ceil((hi[dim - 1] - z0) / dz - 0.5)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
          out.push_back(std::size_t(j) * nx + i);
      return out;
    };
    std::vector<double> sum(pts.size(), 0.0), count(pts.size(), 0.0);
    for_points_in_owned_cells<dim>(P.triangulation.active_cell_iterators(), pts, candidates,
                                   [&](const auto &cell, std::size_t i, const Point<dim> &unit) {
                                     sum[i] += d->phase->value_at(cell, unit);
                                     count[i] += 1;
                                   });
    Utilities::MPI::sum(sum, d->comm, sum);
    Utilities::MPI::sum(count, d->comm, count);
    for (std::size_t i = 0; i < pts.size(); ++i)
      {
        if (count[i] == 0)
          throw NumericalFailure("sample_phase: grid point " + std::to_string(i) + " not found in the mesh");
        sum[i] /= count[i];
      }
    return sum;
  }

  template <int dim>
  std::vector<double> TwoPhaseFlow<dim>::pressure_at(const std::vector<std::pair<double, double>> &points) const
  {
    const auto             &P = *d->problem.d;
    std::vector<Point<dim>> pts;
    for (const auto &[x, z] : points)
      pts.push_back(plane_point<dim>(d->geometry, x, z));
    const auto candidates = [&](const auto &cell) {
      const BoundingBox<dim>   box = cell->bounding_box();
      std::vector<std::size_t> out;
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (box.point_inside(pts[i], 1e-10))
          out.push_back(i);
      return out;
    };
    std::vector<double> sum(pts.size(), 0.0), count(pts.size(), 0.0);
    Vector<double>      local(P.fe.n_dofs_per_cell());
    for_points_in_owned_cells<dim>(P.dof_handler.active_cell_iterators(), pts, candidates,
                                   [&](const auto &cell, std::size_t i, const Point<dim> &unit) {
                                     cell->get_dof_values(P.solution, local);
                                     double p = 0;
                                     for (unsigned int k = 0; k < local.size(); ++k)
                                       p += local[k] * P.fe.shape_value_component(k, unit, dim);
                                     sum[i] += p;
                                     count[i] += 1;
                                   });
    Utilities::MPI::sum(sum, d->comm, sum);
    Utilities::MPI::sum(count, d->comm, count);
    for (std::size_t i = 0; i < pts.size(); ++i)
      sum[i] = count[i] > 0 ? sum[i] / count[i] : std::nan("");
    return sum;
  }

  template <int dim>
  void TwoPhaseFlow<dim>::output_results(const std::filesystem::path &dir, const std::string &base,
                                         const unsigned int cycle) const
  {
    const auto &P = *d->problem.d;
    // Cell means of the material at the assembly's points: the viscosity
    // depends on the phase, which the generic postprocessor cannot see.
    const unsigned int n_cells = P.triangulation.n_active_cells();
    Vector<float>      viscosity(n_cells), density(n_cells), inertial(n_cells), rate(n_cells), level(n_cells),
      subdomain(n_cells);
    {
      const QGauss<dim>    quadrature(2);
      FEValues<dim>        values(P.fe, quadrature,
                           update_values | update_gradients | update_quadrature_points | update_JxW_values);
      MaterialInputs<dim>  in(quadrature.size());
      MaterialOutputs<dim> out(quadrature.size());
      for (const auto &cell : P.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            values.reinit(cell);
            P.evaluate_material(values, in, out);
            double eta = 0, rho = 0, I = 0, g = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              eta += out.viscosity[q], rho += out.density[q], I += out.inertial_number[q],
                g += shear_rate(in.strain_rate[q]);
            const unsigned int k = cell->active_cell_index();
            const double       n = quadrature.size();
            viscosity[k] = eta / n, density[k] = rho / n, inertial[k] = I / n, rate[k] = g / n;
            level[k]     = cell->level();
            subdomain[k] = P.triangulation.locally_owned_subdomain();
          }
    }
    DataOut<dim> data_out;
    data_out.attach_triangulation(P.triangulation);
    data_out.add_data_vector(P.dof_handler, P.solution, StokesProblem<dim>::Data::solution_names(),
                             StokesProblem<dim>::Data::solution_kinds());
    data_out.add_data_vector(d->phase->dofs(), d->phase->current(), "phase");
    data_out.add_data_vector(viscosity, "viscosity", DataOut<dim>::type_cell_data);
    data_out.add_data_vector(density, "density", DataOut<dim>::type_cell_data);
    data_out.add_data_vector(inertial, "inertial_number", DataOut<dim>::type_cell_data);
    data_out.add_data_vector(rate, "shear_rate", DataOut<dim>::type_cell_data);
    data_out.add_data_vector(level, "level", DataOut<dim>::type_cell_data);
    data_out.add_data_vector(subdomain, "subdomain", DataOut<dim>::type_cell_data);
    data_out.build_patches(2);

    if (Utilities::MPI::this_mpi_process(d->comm) == 0)
      std::filesystem::create_directories(dir);
    MPI_Barrier(d->comm);
    const std::string pvtu = data_out.write_vtu_with_pvtu_record(dir.string() + "/", base, cycle, d->comm, 4);
    // The .pvd lists every frame by its physical time (ParaView's time axis).
    // Every rank keeps the list (the checkpoint saves it); the first writes it.
    const std::filesystem::path pvd =
      Utilities::MPI::this_mpi_process(d->comm) == 0 ? dir / (base + ".pvd") : std::filesystem::path();
    if (d->field_series.path() != pvd)
      d->field_series = io::PvdCollection(pvd, d->field_series.frames());
    d->field_series.add(d->time, pvtu);
  }

  // Member-wise instantiation: the class itself is instantiated in
  // two_phase_flow.cc.
#define GRANULAR_INSTANTIATE(dim)                                                                       \
  template std::vector<double> TwoPhaseFlow<dim>::sample_phase(unsigned int, unsigned int) const;        \
  template std::vector<double> TwoPhaseFlow<dim>::pressure_at(const std::vector<std::pair<double, double>> &) \
    const;                                                                                               \
  template void TwoPhaseFlow<dim>::output_results(const std::filesystem::path &, const std::string &,    \
                                                  unsigned int) const;
  GRANULAR_INSTANTIATE(2)
  GRANULAR_INSTANTIATE(3)
#undef GRANULAR_INSTANTIATE
} // namespace granular::continuum
