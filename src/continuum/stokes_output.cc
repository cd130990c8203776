// StokesProblem: what leaves the solver — ParaView files, line profiles,
// error norms. All three loop over locally owned cells only and combine
// with MPI, so every rank gets the same numbers.
#include "stokes_data.h"

#include <granular/core/errors.h>
#include <granular/io/pvd.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>


namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    // Viscosity, inertial number and shear rate at the output points, from
    // the same material evaluation the assembly uses.
    template <int dim>
    class MaterialPostprocessor : public DataPostprocessor<dim>
    {
    public:
      MaterialPostprocessor(const MaterialModel<dim> &material, double delta)
        : material(material), delta(delta)
      {}

      void evaluate_vector_field(const DataPostprocessorInputs::Vector<dim> &inputs,
                                 std::vector<Vector<double>> &computed) const override
      {
        const unsigned int   n = inputs.solution_values.size();
        MaterialInputs<dim>  in(n);
        MaterialOutputs<dim> out(n);
        in.regularization_shear_rate = delta;
        for (unsigned int q = 0; q < n; ++q)
          {
            in.position[q] = inputs.evaluation_points[q];
            Tensor<2, dim> grad;
            for (unsigned int c = 0; c < dim; ++c)
              {
                in.velocity[q][c] = inputs.solution_values[q][c];
                grad[c]           = inputs.solution_gradients[q][c];
              }
            in.strain_rate[q] = symmetrize(grad);
            in.pressure[q]    = inputs.solution_values[q][dim];
          }
        material.evaluate(in, out);
        for (unsigned int q = 0; q < n; ++q)
          {
            computed[q][0] = out.viscosity[q];
            computed[q][1] = out.inertial_number[q];
            computed[q][2] = shear_rate(in.strain_rate[q]);
          }
      }
      std::vector<std::string> get_names() const override
      {
        return {"viscosity", "inertial_number", "shear_rate"};
      }
      UpdateFlags get_needed_update_flags() const override
      {
        return update_values | update_gradients | update_quadrature_points;
      }

    private:
      const MaterialModel<dim> &material;
      double                    delta;
    };
  } // namespace

  template <int dim>
  std::vector<std::string> StokesProblem<dim>::Data::solution_names()
  {
    std::vector<std::string> names(dim, "velocity");
    names.push_back("pressure");
    return names;
  }

  template <int dim>
  std::vector<DataComponentInterpretation::DataComponentInterpretation> StokesProblem<dim>::Data::solution_kinds()
  {
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    kinds.push_back(DataComponentInterpretation::component_is_scalar);
    return kinds;
  }

  template <int dim>
  void StokesProblem<dim>::output_results(const std::filesystem::path &dir,
                                          const std::string           &base,
                                          unsigned int                 cycle,
                                          const double                 time) const
  {
    const auto names = Data::solution_names();
    const auto kinds = Data::solution_kinds();

    const MaterialPostprocessor<dim> postprocessor(*d->material, d->regularization_shear_rate);
    DataOut<dim>                     data_out;
    data_out.attach_dof_handler(d->dof_handler);
    data_out.add_data_vector(d->solution, names, DataOut<dim>::type_dof_data, kinds);
    data_out.add_data_vector(d->solution, postprocessor);
    Vector<float> subdomain(d->triangulation.n_active_cells());
    subdomain = static_cast<float>(d->triangulation.locally_owned_subdomain());
    data_out.add_data_vector(subdomain, "subdomain");
    data_out.build_patches(2); // Q2 velocity: two subdivisions show the curvature

    // Rank 0 creates the directory; the others must not write before it exists.
    if (Utilities::MPI::this_mpi_process(d->comm) == 0)
      std::filesystem::create_directories(dir);
    MPI_Barrier(d->comm);
    const std::string pvtu = data_out.write_vtu_with_pvtu_record(dir.string() + "/", base, cycle, d->comm, 4);
    if (Utilities::MPI::this_mpi_process(d->comm) == 0)
      {
        // The .pvd lists the frames 0..cycle; ParaView opens it as a series.
        // Frames of a run this object did not write (a resumed run) come
        // from the .pvd already there.
        const std::filesystem::path pvd = dir / (base + ".pvd");
        auto series = d->pvd_series.find(pvd.string());
        if (series == d->pvd_series.end())
          series = d->pvd_series.emplace(pvd.string(), io::PvdCollection::resume(pvd, cycle)).first;
        series->second.set(cycle, time >= 0 ? time : static_cast<double>(cycle), pvtu);
      }
  }

  template <int dim>
  io::Table StokesProblem<dim>::line_profile(const Point<dim> &a,
                                             const Point<dim> &b,
                                             unsigned int      n_points) const
  {
    if (n_points < 2)
      throw InternalError("line_profile: at least 2 points needed, got " + std::to_string(n_points));
    const char *axis[3] = {"x_m", "y_m", "z_m"};
    const char *vel[3]  = {"u_x_m_per_s", "u_y_m_per_s", "u_z_m_per_s"};
    std::vector<std::string> columns{"s_m"};
    for (unsigned int k = 0; k < dim; ++k)
      columns.push_back(axis[k]);
    for (unsigned int k = 0; k < dim; ++k)
      columns.push_back(vel[k]);
    for (const char *c : {"p_Pa", "viscosity_Pa_s", "shear_rate_per_s", "inertial_number"})
      columns.push_back(c);
    const unsigned int n_fields = dim + 4;

    // Each rank evaluates the points inside its own cells; a point on a
    // face shared by cells is averaged over them (sum and count reduced).
    std::vector<double>  sums(n_points * n_fields, 0.0), counts(n_points, 0.0);
    const MappingQ1<dim> mapping;
    for (const auto &cell : d->dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int i = 0; i < n_points; ++i)
          {
            const Point<dim> p = a + (b - a) * (double(i) / (n_points - 1));
            if (!cell->point_inside(p))
              continue;
            const Point<dim> unit = GeometryInfo<dim>::project_to_unit_cell(mapping.transform_real_to_unit_cell(cell, p));
            FEValues<dim> fe_values(mapping, d->fe, Quadrature<dim>(unit),
                                    update_values | update_gradients | update_quadrature_points);
            fe_values.reinit(cell);
            MaterialInputs<dim>  in(1);
            MaterialOutputs<dim> out(1);
            d->evaluate_material(fe_values, in, out);
            std::vector<double> f;
            for (unsigned int k = 0; k < dim; ++k)
              f.push_back(in.velocity[0][k]);
            f.insert(f.end(), {in.pressure[0], out.viscosity[0], shear_rate(in.strain_rate[0]),
                               out.inertial_number[0]});
            for (unsigned int k = 0; k < n_fields; ++k)
              sums[i * n_fields + k] += f[k];
            counts[i] += 1;
          }
    Utilities::MPI::sum(sums, d->comm, sums);
    Utilities::MPI::sum(counts, d->comm, counts);

    io::Table table(columns);
    for (unsigned int i = 0; i < n_points; ++i)
      {
        if (counts[i] == 0)
          throw InternalError("line_profile: point " + std::to_string(i) + " lies outside the domain");
        const Point<dim>    p = a + (b - a) * (double(i) / (n_points - 1));
        std::vector<double> row{p.distance(a)};
        for (unsigned int k = 0; k < dim; ++k)
          row.push_back(p[k]);
        for (unsigned int k = 0; k < n_fields; ++k)
          row.push_back(sums[i * n_fields + k] / counts[i]);
        table.add_row(row);
      }
    return table;
  }

  template <int dim>
  ErrorNorms StokesProblem<dim>::velocity_error(const VelocityFunction &exact) const
  {
    const FEValuesExtractors::Vector velocities(0);
    // L2 by a Gauss rule exact for the Q2 part; max over equispaced points
    // that include the vertices and edges, where the surface error peaks.
    const QGauss<dim>          gauss(d->fe.degree + 2);
    const QIterated<dim>       sample(QTrapezoid<1>(), 5);
    FEValues<dim>              fe_gauss(d->fe, gauss, update_values | update_quadrature_points | update_JxW_values);
    FEValues<dim>              fe_sample(d->fe, sample, update_values | update_quadrature_points);
    std::vector<Tensor<1, dim>> u_g(gauss.size()), u_s(sample.size());
    double                      l2 = 0, max = 0;
    for (const auto &cell : d->dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_gauss.reinit(cell);
          fe_gauss[velocities].get_function_values(d->solution, u_g);
          for (unsigned int q = 0; q < gauss.size(); ++q)
            l2 += (u_g[q] - exact(fe_gauss.quadrature_point(q))).norm_square() * fe_gauss.JxW(q);
          fe_sample.reinit(cell);
          fe_sample[velocities].get_function_values(d->solution, u_s);
          for (unsigned int q = 0; q < sample.size(); ++q)
            max = std::max(max, (u_s[q] - exact(fe_sample.quadrature_point(q))).norm());
        }
    return {std::sqrt(Utilities::MPI::sum(l2, d->comm)), Utilities::MPI::max(max, d->comm)};
  }

#define GRANULAR_INSTANTIATE(dim)                                                          \
  template void StokesProblem<dim>::output_results(const std::filesystem::path &,            \
                                                   const std::string &, unsigned int, double) \
    const;                                                                                   \
  template io::Table StokesProblem<dim>::line_profile(const Point<dim> &, const Point<dim> &, \
                                                      unsigned int) const;                   \
  template ErrorNorms StokesProblem<dim>::velocity_error(const VelocityFunction &) const;      \
  template std::vector<std::string> StokesProblem<dim>::Data::solution_names();               \
  template std::vector<DataComponentInterpretation::DataComponentInterpretation>               \
  StokesProblem<dim>::Data::solution_kinds();
  GRANULAR_INSTANTIATE(2)
  GRANULAR_INSTANTIATE(3)
#undef GRANULAR_INSTANTIATE
} // namespace granular::continuum
