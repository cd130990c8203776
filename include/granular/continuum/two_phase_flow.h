#ifndef granular_continuum_two_phase_flow_h
#define granular_continuum_two_phase_flow_h

/**
 * @file
 * Two-phase incompressible flow: the Stokes/Navier–Stokes problem of
 * stokes_problem.h with a material that reads an advected phase field c
 * (c = 1 heavy, 0 light; TwoPhaseMaterial), on one mesh that adapts to
 * the interface. One step (t^n → t^{n+1}):
 *
 *  1. the flow at t^{n+1} with the phase extrapolated to it,
 *     c* = c^n + ω (c^n − c^{n−1}), ω = Δt_n/Δt_{n−1}:
 *       inertia:     one BDF2 step of TimeStepper (rejection, CFL, growth);
 *       no inertia:  a quasi-static Stokes solve warm-started from the last
 *                    velocity (no ρ∂u/∂t), Δt from the CFL bound;
 *  2. the phase advected with u^{n+1} by BDF2 on the same Δt (phase_field.h:
 *     continuous Q1 with entropy viscosity, conserving each phase's volume);
 *  3. every Interval steps: refine where c varies across a cell (max − min
 *     of its nodal values above Refinement threshold, plus the neighbouring
 *     cells), coarsen elsewhere, between Minimum and Maximum level, and
 *     transfer u^n, u^{n−1}, c^n, c^{n−1} together.
 *
 * The first order operator splitting in step 1 is made second order by
 * the extrapolation (a step that is retried with a shorter Δt keeps the ω
 * of the first try; docs/theory/two_phase.md).
 */

#include <granular/continuum/boundary_conditions.h>
#include <granular/continuum/darcy_gas.h>
#include <granular/continuum/box_geometry.h>
#include <granular/continuum/material_model.h>
#include <granular/continuum/stokes_parameters.h>
#include <granular/continuum/time_stepper.h>
#include <granular/continuum/time_stepping_parameters.h>

#include <mpi.h>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace granular::continuum
{
  struct TwoPhaseOptions
  {
    /// Phase-field stabilisation and solver (phase_field.h).
    double entropy_beta           = 0.052;
    double entropy_c_R            = 0.11;
    double phase_solver_tolerance = 1e-12;
    /// Adaptive refinement at the interface. Levels count from the coarse
    /// mesh (level 0); the mesh starts at Minimum level everywhere.
    bool         adaptive             = false;
    unsigned int adapt_interval       = 5;    ///< [steps]
    unsigned int minimum_level        = 0;
    unsigned int maximum_level        = 0;
    double       refinement_threshold = 0.05; ///< max − min of c on a cell [-]

    /// Throws InputError naming the entry if a value is out of range (the
    /// quasi-static steps take CFL number, Initial and Maximum time step
    /// from the TimeSteppingParameters, whose CFL number must then be > 0).
    void validate(const TimeSteppingParameters &stepping) const;
  };

  /// What one step of the two-phase flow did and where it left the phases.
  struct TwoPhaseStepReport
  {
    StepReport   flow;                 ///< the flow part (no inertia: one "step" of the quasi-static solve)
    unsigned int phase_iterations = 0; ///< GMRES of the advection
    bool         adapted          = false;
    double       volume_heavy = 0, volume_light = 0; ///< ∫c, ∫(1−c) [m^dim]
    double       phase_min = 0, phase_max = 0;       ///< nodal bounds (undershoot < 0, overshoot > 1)
    double       v_rms = 0, u_max = 0;               ///< [m/s] over the domain
    unsigned long n_dofs = 0;                        ///< flow + phase
    unsigned int gas_iterations = 0;                 ///< Picard iterations of the Darcy gas (0: none)
    double       gas_floor_pressure = 0;             ///< [Pa] the Darcy gas' pressure on the floor
    double       gas_wall_time = 0;                  ///< [s] spent in the Darcy gas' solve (part of flow.wall_time)
  };

  template <int dim>
  class TwoPhaseFlow
  {
  public:
    using PhaseFunction = std::function<double(const dealii::Point<dim> &)>;

    /// `geometry.global_refinements` is replaced by the settings' Minimum
    /// level. Throws InputError for bad settings.
    TwoPhaseFlow(MPI_Comm                                  comm,
                 BoxGeometry                               geometry,
                 const BoundaryConditions                 &boundary_conditions,
                 std::shared_ptr<const MaterialModel<dim>> material,
                 const StokesParameters                     &stokes,
                 const TimeSteppingParameters               &stepping,
                 const TwoPhaseOptions                   &settings);
    ~TwoPhaseFlow();

    /// Builds the mesh, refines it (Maximum − Minimum level times) around
    /// the initial interface of c0, interpolates c0, and starts from rest.
    void start(const PhaseFunction &c0);

    /// The gas as a Darcy flow through the bed (darcy_gas.h), solved with
    /// the phase before every flow solve, its force added to the
    /// material's body force (whose support of the weight must then be
    /// zero). Call before start() or load_checkpoint().
    void enable_darcy_gas(const DarcyGasParameters &parameters);

    /// Where the flow may keep scratch files (the run's output directory,
    /// seen by every rank). With one, the mesh is written there and read
    /// back after each adaptation, so that a run and its resume from a
    /// checkpoint hold their cells in the same order and go on bit for bit
    /// alike; without (the default) an adapted mesh keeps the order of its
    /// history and a resume agrees only to the solvers' tolerances.
    void set_scratch_directory(const std::filesystem::path &dir);

    /// One step not passing t_stop. NumericalFailure on collapse or a
    /// failed solve: the last accepted state stays the current one.
    TwoPhaseStepReport step(double t_stop);

    double       time() const;
    unsigned int step_number() const;
    bool         finished() const;
    unsigned long n_dofs() const;
    double        min_cell_size() const;

    /// The state after start() or the last step (volumes, bounds, speeds).
    TwoPhaseStepReport measure() const;

    /// Values on the grid x_i = x_lo + (i + ½) Δx (nx points over the box
    /// width), z_j likewise (nz over the height), at mid-depth in 3D;
    /// returned as values[j nx + i]. Collective, the same on every rank.
    std::vector<double> sample_phase(unsigned int nx, unsigned int nz) const;
    /// Pressure [Pa] at arbitrary points (x, z) of the vertical mid-plane.
    /// Points outside the box are clamped onto it. Collective.
    std::vector<double> pressure_at(const std::vector<std::pair<double, double>> &points) const;

    /// <base>_<cycle>.pvtu (+ .vtu per rank) and <base>.pvd indexed by
    /// physical time: velocity, pressure, phase, viscosity, density,
    /// inertial number, shear rate (cell means of the material), level.
    void output_results(const std::filesystem::path &dir, const std::string &base, unsigned int cycle) const;

    /// Writes a restart checkpoint into dir/checkpoint, replacing the last
    /// one atomically: the mesh, u^n and u^{n−1} (the quasi-static velocity
    /// twice without inertia), c^n and c^{n−1}, the stepping state and the
    /// field output's frame list, plus the caller's `extra` numbers and
    /// `files` (name -> contents). Collective.
    void save_checkpoint(const std::filesystem::path              &dir,
                         const std::map<std::string, double>      &extra,
                         const std::map<std::string, std::string> &files) const;
    /// Instead of start(c0): the state of the checkpoint in dir, which
    /// goes on exactly as the run that wrote it would have. Returns the
    /// caller's extra numbers and fills `files`. InputError naming the file
    /// if there is none, it is damaged or it does not fit this set-up.
    /// Collective.
    std::map<std::string, double> load_checkpoint(const std::filesystem::path        &dir,
                                                  std::map<std::string, std::string> *files);
    /// Checks dir's newest complete checkpoint without a flow (a scene
    /// refuses a bad one before it writes anything); returns its state
    /// (time, step_number, ... and the extra numbers) and fills `files`.
    static std::map<std::string, double> read_checkpoint(const std::filesystem::path        &dir,
                                                         std::map<std::string, std::string> *files);

  private:
    /// Step 3 of the header: flag the interface band, transfer, rebuild.
    void adapt_mesh();

    struct Data;
    std::unique_ptr<Data> d;
  };
} // namespace granular::continuum

#endif
