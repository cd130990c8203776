#ifndef granular_continuum_two_phase_flow_data_h
#define granular_continuum_two_phase_flow_data_h

// Private to src/continuum: the state behind TwoPhaseFlow<dim>, shared by
// the stepping (two_phase_flow.cc) and the sampling and output
// (two_phase_output.cc).

#include "phase_field.h"
#include "time_stepper_data.h"

#include <granular/continuum/two_phase_flow.h>
#include <granular/io/pvd.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace granular::continuum
{
  template <int dim>
  struct TwoPhaseFlow<dim>::Data
  {
    Data(MPI_Comm comm, const BoxGeometry &geometry, const BoundaryConditions &bcs,
         std::shared_ptr<const MaterialModel<dim>> material, const StokesParameters &stokes,
         const TimeSteppingParameters &stepping, const TwoPhaseOptions &settings)
      : comm(comm)
      , geometry(geometry)
      , stepping(stepping)
      , settings(settings)
      , problem(comm, geometry, bcs, std::move(material), stokes)
    {}

    /// The material reads c at its quadrature points (after start() or a
    /// restart has set the phase up).
    void connect_phase_to_material()
    {
      PhaseField<dim> &c = *phase;
      problem.d->composition_at = [&c](const typename dealii::Triangulation<dim>::cell_iterator &cell,
                                       const dealii::FEValues<dim> &values, std::vector<double> &out) {
        c.values_on_cell(cell, values, out);
      };
      if (gas)
        problem.d->extra_body_force_at = [this](const typename dealii::Triangulation<dim>::cell_iterator &cell,
                                                const dealii::FEValues<dim>               &values,
                                                std::vector<dealii::Tensor<1, dim>>       &out) {
          gas->force_on_cell(cell, values, problem.d->composition_at, out);
        };
    }

    /// The Darcy gas with the phase the next flow solve sees; 0 without gas.
    unsigned int solve_gas()
    {
      if (!gas)
        return 0;
      const auto         start = std::chrono::steady_clock::now();
      const unsigned int n     = gas->solve(problem.d->composition_at);
      gas_wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return n;
    }

    MPI_Comm                           comm;
    BoxGeometry                        geometry;
    TimeSteppingParameters               stepping;
    TwoPhaseOptions                   settings;
    StokesProblem<dim>                 problem;
    std::unique_ptr<TimeStepper<dim>>  stepper; ///< with inertia only
    std::unique_ptr<PhaseField<dim>>   phase;
    std::unique_ptr<DarcyGas<dim>>     gas; ///< `Gas flow = darcy` only
    double                             gas_wall_time = 0; ///< [s] of the last solve_gas()
    std::vector<bool>                  periodic;

    double       time          = 0.0;
    double       previous_step = 0.0; ///< Δt_{n−1} [s]; 0 before the first step
    double       next_step     = 0.0; ///< quasi-static: the step to try next [s]
    unsigned int step_number   = 0;
    bool         solved_once   = false; ///< quasi-static: the first solve continues from zero
    mutable std::vector<io::PvdFrame> pvd_records; ///< the field frames, by physical time
  };

} // namespace granular::continuum

#endif
