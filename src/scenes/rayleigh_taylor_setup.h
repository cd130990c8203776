#ifndef granular_scenes_rayleigh_taylor_setup_h
#define granular_scenes_rayleigh_taylor_setup_h

// Private to src/scenes: everything the rayleigh_taylor scene reads from its
// parameter file (declared and parsed here, checked before anything is
// written), and what follows from it without a mesh: the two media, the
// initial interface z = f(x[, y]), the gas support, and the linear-theory
// prediction for the same box.

#include <granular/analysis/fingering_analysis.h>
#include <granular/continuum/boundary_conditions.h>
#include <granular/continuum/box_geometry.h>
#include <granular/continuum/stokes_parameters.h>
#include <granular/continuum/time_stepping_parameters.h>
#include <granular/continuum/two_phase_flow.h>
#include <granular/continuum/two_phase_material.h>
#include <granular/fluidization/fluidization_model.h>
#include <granular/rheology/viscosity_law.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace granular
{
  /// One medium as the file describes it.
  struct RtMedium
  {
    std::string                             name; ///< "Heavy medium" / "Light medium"
    double                                  particle_density = 0, solid_fraction = 0, grain_diameter = 0;
    std::shared_ptr<rheology::ViscosityLaw> law;
    std::string                             law_name;
    std::optional<double>                   newtonian_viscosity; ///< set when Law = newtonian
    std::optional<double>                   static_friction;     ///< μ_s when Law = mu(I)
    double bulk_density() const { return solid_fraction * particle_density; }
  };

  /// The linear-stability prediction for the simulated box (finite layers
  /// and walls; stability/layered_system.h), mode by mode.
  struct RtPrediction
  {
    bool                available = false; ///< both media Newtonian
    std::string         why_not;
    std::vector<double> k_per_m;           ///< ordinary wavenumbers of the box's modes
    std::vector<double> n_per_s;
    double              k_c_per_m = 0, n_c_per_s = 0; ///< the fastest of them
    double              driving_gravity = 0;          ///< g_equiv of the net-weight difference [m/s^2]
  };

  struct RayleighTaylorSetup
  {
    unsigned int dimension = 2;
    double       width = 0.2, depth = 0.01, heavy_thickness = 0.1, light_thickness = 0.1;
    std::vector<unsigned int> coarse_cells;
    std::string  mesh_file;
    std::string  boundary_text;
    continuum::BoundaryConditions boundary_conditions;
    double       minimum_pressure = 1e-3;

    std::string  interface_function; ///< muparser in x (and y in 3D); empty = flat
    double       interface_width = 0;
    double       random_amplitude = 0;
    unsigned int random_modes = 16, random_seed = 1;
    bool         random_flat = false; ///< equal amplitudes (random signs/phases) instead of Gaussian ones
    /// Initial interface/Profile file: its interface (x, z at its first
    /// time), the mean height removed; empty: none.
    std::string         profile_file;
    std::vector<double> profile_x, profile_z;

    RtMedium heavy, light;
    continuum::MixingRule viscosity_mixing = continuum::MixingRule::arithmetic;
    continuum::MixingRule density_mixing   = continuum::MixingRule::arithmetic;
    fluidization::FluidizationModel fluidization;
    fluidization::SupportFractions  support;
    /// Subsection "Gas solver" (the Darcy gas' Picard tolerance and limit).
    continuum::DarcyGasParameters   gas_solver;

    continuum::StokesParameters       stokes;
    continuum::TimeSteppingParameters stepping;
    continuum::TwoPhaseOptions     two_phase;

    double       output_interval = 0.1;       ///< [s] statistics, interface, spectrum
    double       field_interval  = 1.0;       ///< [s] ParaView fields; 0: first and last only
    unsigned int interface_samples = 0;       ///< grid points across the width; 0: two per finest cell
    bool         spectrum_from_contour = true; ///< else the equivalent height (column integral)
    /// The growth-rate analysis (Minimum wavelength 0: 8 finest cells).
    analysis::FingeringFitParameters fit;
    double       seeded_wavelength = 0;       ///< [m] > 0: report this mode's growth against the theory
    double       wall_margin = 0;             ///< [m]
    std::string  spectrum_basis = "auto";
    unsigned int snapshots = 6;
    double       yield_mu_s = 0.38, yield_critical = 15.7;
    bool         yield_mu_s_from_law = true;
    /// The dispersion scene's modes of the box up to this index.
    unsigned int theory_modes = 24;

    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads and checks everything (InputError naming the entry).
    void parse_parameters(dealii::ParameterHandler &prm);

    double height() const { return heavy_thickness + light_thickness; }
    double interface_height() const { return light_thickness; }
    bool   periodic_sides() const;
    continuum::BoxGeometry geometry() const;
    /// The net weight per volume of each medium [N/m^3] ((1 − s) φ ρ g).
    double net_weight(const RtMedium &m, double s) const;
    /// The gas' drag on a medium's motion (Fluidization/Drag on grain motion).
    fluidization::DragFriction drag(bool heavy_medium) const;

    template <int dim>
    std::shared_ptr<continuum::TwoPhaseMaterial<dim>> make_material() const;
    /// Fluidization/Gas flow = darcy: the gas pressure is solved through the
    /// bed and carries the weight (the material's support fractions are 0).
    bool darcy_gas() const { return fluidization.flow == fluidization::GasFlow::darcy; }
    /// [Pa] The pressure floor of the media's laws: Minimum pressure, or
    /// the vibration's agitation pressure if larger (Fluidization/Agitation pressure).
    double law_pressure_floor() const;
    /// The two media as the Darcy gas sees them (Koch–Hill at their grains).
    continuum::DarcyGasParameters darcy_gas_parameters() const;
    /**
     * The support fractions that reduce the driving weights: `support`
     * with the column gas; none with the Darcy gas, whose force is the
     * gradient of a continuous pressure and so cannot drive or resist an
     * incompressible motion (it shifts the contact pressure only): the
     * whole density contrast drives (docs/theory/two_phase.md §2c).
     */
    fluidization::SupportFractions driving_support() const
    {
      return darcy_gas() ? fluidization::SupportFractions{} : support;
    }
    /// [Pa] The gas pressure on the floor of the flat bed with the gas
    /// straight up the columns: the Darcy gas' value before the interface moves.
    double column_floor_pressure() const;
    /// z = f(x[, y]) of the initial interface, noise included.
    std::function<double(double x, double y)> interface_shape() const;
    /// Reads Initial interface/Profile file into profile_x, profile_z (InputError naming the entry).
    void read_profile_file();
    /// The profile's cosine coefficients a_1.. for the modes of at least four finest cells.
    std::vector<double> profile_modes() const;
    RtPrediction predict() const;
    /// [m] The shortest wavelength of the random noise (2 Width / Random
    /// modes between walls, Width / Random modes periodic); 0 without noise.
    double shortest_seeded_wavelength() const;
    /// [m] The finest cells the mesh will have (Maximum level, or the
    /// uniform level without adaptation).
    double finest_cell_height() const;
    double finest_cell_width() const;

  private:
    // The phases of parse_parameters, in its order.
    void parse_box(dealii::ParameterHandler &prm);             ///< the scene's own subsection
    void parse_initial_interface(dealii::ParameterHandler &prm);
    void parse_media_and_gas(dealii::ParameterHandler &prm);   ///< media, mixing, yield, fluidization
    void parse_solvers(dealii::ParameterHandler &prm);         ///< phase field, refinement, Stokes, time stepping
    /// The entries against each other and the mesh the run will have.
    void check_consistency() const;
    /// InputError naming the entry for an initial interface that is not one
    /// finite height inside the box, uses y in 2D, or noise the mesh cannot hold.
    void check_initial_interface() const;
  };
} // namespace granular

#endif
