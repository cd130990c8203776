#ifndef granular_continuum_time_stepper_data_h
#define granular_continuum_time_stepper_data_h

// Private to src/continuum: the state behind TimeStepper<dim>, shared by the
// stepping (time_stepper.cc) and the checkpoint (time_stepper_checkpoint.cc).

#include "stokes_data.h"

#include <granular/continuum/time_stepper.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <vector>

namespace granular::continuum
{
  /// max over cells of max_q |u| / h_K [1/s] (h_K the shortest cell edge):
  /// the advective rate that CFL bounds divide. Collective.
  template <int dim, class ProblemData, class Vector>
  double advective_rate(const ProblemData &P, const Vector &u)
  {
    const dealii::FEValuesExtractors::Vector velocities(0);
    const dealii::QGauss<dim>                quadrature(P.fe.degree + 1);
    dealii::FEValues<dim>                    fe_values(P.fe, quadrature, dealii::update_values);
    std::vector<dealii::Tensor<1, dim>>      values(quadrature.size());
    double                                   rate = 0.0;
    for (const auto &cell : P.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[velocities].get_function_values(u, values);
          double umax = 0.0;
          for (const auto &v : values)
            umax = std::max(umax, v.norm());
          rate = std::max(rate, umax / cell->minimum_vertex_distance());
        }
    return dealii::Utilities::MPI::max(rate, P.comm);
  }

  template <int dim>
  struct TimeStepper<dim>::Data
  {
    using ProblemData = typename StokesProblem<dim>::Data;
    using BlockVector = typename ProblemData::BlockVector;

    Data(StokesProblem<dim> &problem, const TimeSteppingParameters &settings)
      : problem(problem), settings(settings)
    {}

    ProblemData &operator_data() const { return *problem.d; }
    /// Ghosted copies of u^n and u^{n−1} (and the ghosted history) on the
    /// problem's current DoF layout.
    void reinit_vectors();

    StokesProblem<dim>  &problem;
    TimeSteppingParameters settings;

    double       time           = 0.0;
    double       time_step      = 0.0; ///< the next step to try [s]
    double       previous_step  = 0.0; ///< Δt_{n−1} [s] (0 before the first step)
    unsigned int step_number    = 0;
    bool         started        = false;
    /// False at rest: the pressure is not known yet, so the first step
    /// begins with one linear solve at the reference viscosity.
    bool         pressure_known = false;

    BlockVector current, previous; ///< u^n, u^{n−1} (velocity and pressure), ghosted
    BlockVector history;           ///< (β u^n − γ u^{n−1})/Δt, ghosted
  };
} // namespace granular::continuum

#endif
