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
#include <filesystem>
#include <functional>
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
      gas_wall_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return n;
    }

    /// The mesh (p4est's save, as `file` plus its data files) with the
    /// flow's two levels (u^n, u^{n−1}; the quasi-static velocity twice)
    /// and the phase's c^n, c^{n−1}: the one format of a checkpoint and of
    /// the reordering below. Collective.
    void save_mesh_and_fields(const std::filesystem::path &file) const;
    /// The mesh rebuilt from the coarse mesh and `file`, the DoFs set up and
    /// the fields of save_mesh_and_fields restored. `check_dofs` runs after
    /// the DoFs are set up and before the fields are read (it may throw).
    void load_mesh_and_fields(const std::filesystem::path &file, const std::function<void()> &check_dofs);
    /// After an adaptation: the mesh written to the scratch directory and
    /// read back. p4est rebuilds a loaded mesh level by level from the
    /// coarse cells, while an adapted one keeps its cells in the order its
    /// history of refining and coarsening left; the order decides the DoF
    /// numbering, the AMG's aggregates and the order of every sum, so only
    /// a run whose meshes are all rebuilt this way goes on bit for bit like
    /// its resume from a checkpoint. No-op without a scratch directory.
    void rebuild_mesh_in_canonical_order();

    std::filesystem::path              scratch_directory; ///< empty: no reordering
    MPI_Comm                           comm;
    BoxGeometry                        geometry;
    TimeSteppingParameters               stepping;
    TwoPhaseOptions                   settings;
    StokesProblem<dim>                 problem;
    std::unique_ptr<TimeStepper<dim>>  stepper; ///< with inertia only
    std::unique_ptr<PhaseField<dim>>   phase;
    std::unique_ptr<DarcyGas<dim>>     gas; ///< `Gas flow = darcy` only
    double                             gas_wall_time = 0; ///< [s] of the solve_gas() calls of the current step
    std::vector<bool>                  periodic;

    double       time          = 0.0;
    double       previous_step = 0.0; ///< Δt_{n−1} [s]; 0 before the first step
    double       next_step     = 0.0; ///< quasi-static: the step to try next [s]
    unsigned int step_number   = 0;
    bool         solved_once   = false; ///< quasi-static: the first solve continues from zero
    /// The field frames, by physical time; its file is set by the first
    /// output_results (the series travels in the checkpoint).
    mutable io::PvdCollection field_series{std::filesystem::path()};
  };

} // namespace granular::continuum

#endif
