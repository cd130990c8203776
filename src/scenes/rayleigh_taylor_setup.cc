// The rayleigh_taylor scene's parameters: declaration, parsing and checks,
// and what follows from them before a mesh exists (rayleigh_taylor_setup.h).
#include "rayleigh_taylor_setup.h"

#include <granular/analysis/fingering_parameters.h>
#include <granular/analysis/interface_seed.h>
#include <granular/core/errors.h>
#include <granular/core/parameter_file.h>
#include <granular/io/csv.h>
#include <granular/rheology/rheology_factory.h>
#include <granular/stability/floquet.h>
#include <granular/stability/layered_system.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>

namespace granular
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  namespace
  {
    const char *section = "Rayleigh-Taylor";

    void declare_medium(ParameterHandler &prm, const std::string &name, const char *rho, const char *d,
                        const char *what)
    {
      prm.enter_subsection(name);
      prm.declare_entry("Particle density", rho, Patterns::Double(1e-6, 1e6),
                        std::string("[kg/m^3] Particle density rho_p of the ") + what + " medium.");
      prm.declare_entry("Solid fraction", "0.6", Patterns::Double(1e-6, 1.0),
                        "[-] Bulk solid fraction phi; the bulk density is phi rho_p.");
      prm.declare_entry("Grain diameter", d, Patterns::Double(0, 1),
                        "[m] Grain diameter d (inertial number, Koch-Hill drag). With Law = mu(I) it must "
                        "equal the law's own Grain diameter.");
      rheology::declare_rheology_parameters(prm);
      prm.leave_subsection();
    }

    // A number as a message shows it: 6 significant digits, 1e-09 not 0.000000.
    std::string number(double x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }

    RtMedium parse_medium(ParameterHandler &prm, const std::string &name)
    {
      RtMedium m;
      m.name = name;
      prm.enter_subsection(name);
      m.particle_density = prm.get_double("Particle density");
      m.solid_fraction   = prm.get_double("Solid fraction");
      m.grain_diameter   = prm.get_double("Grain diameter");
      rheology::Rheology r;
      try
        {
          r = rheology::create_rheology(prm);
          // Read but used only by the output's φ(I): checked all the same
          // (φ_min < φ_max), so that an inconsistent pair is not silent.
          (void)rheology::create_dilatancy_law(prm);
        }
      catch (const InputError &e)
        {
          prm.leave_subsection();
          throw InputError(name + "/Rheology: " + e.what());
        }
      // What the factory parsed, not the entries a second time.
      m.law      = r.law;
      m.law_name = r.parameters.law_name;
      if (m.law_name == "newtonian")
        m.newtonian_viscosity = r.parameters.viscosity;
      if (r.parameters.mu_of_i)
        {
          const rheology::MuOfIParameters &mu = *r.parameters.mu_of_i;
          m.static_friction                   = mu.mu_s;
          const auto differs = [](double a, double b) { return std::abs(a - b) > 1e-9 * std::abs(b); };
          if (differs(mu.grain_diameter, m.grain_diameter) || differs(mu.grain_density, m.particle_density))
            {
              prm.leave_subsection();
              throw InputError(name + ": Rheology/mu(I)/Grain diameter and Grain density (" +
                               std::to_string(mu.grain_diameter) + " m, " + std::to_string(mu.grain_density) +
                               " kg/m^3) must equal the medium's Grain diameter and Particle density (" +
                               std::to_string(m.grain_diameter) + " m, " + std::to_string(m.particle_density) +
                               " kg/m^3): the law's I must be that of these grains");
            }
        }
      prm.leave_subsection();
      return m;
    }

    /// "left: free slip, ..." -> "0: free slip, ..." for a box in dim dimensions.
    std::string side_names_to_ids(const std::string &text, unsigned int dim)
    {
      const std::map<std::string, std::string> ids2{{"left", "0"}, {"right", "1"}, {"bottom", "2"}, {"top", "3"}};
      const std::map<std::string, std::string> ids3{{"left", "0"},  {"right", "1"}, {"front", "2"},
                                                    {"back", "3"},  {"bottom", "4"}, {"top", "5"}};
      const auto &ids = dim == 2 ? ids2 : ids3;
      std::string out;
      for (const std::string &item : dealii::Utilities::split_string_list(text, ','))
        {
          const auto colon = item.find(':');
          if (colon == std::string::npos)
            throw InputError(std::string(section) + "/Boundary conditions: '" + item +
                             "' is not 'side: condition' (sides: left, right, bottom, top" +
                             (dim == 3 ? ", front, back" : "") + ")");
          const std::string side = dealii::Utilities::trim(item.substr(0, colon));
          if (dim == 2 && (side == "front" || side == "back"))
            continue; // the 3D slab's walls; a 2D box has none
          const auto it = ids.find(side);
          if (it == ids.end())
            throw InputError(std::string(section) + "/Boundary conditions: unknown side '" + side +
                             "' (allowed: left, right, bottom, top" + (dim == 3 ? ", front, back" : "") + ")");
          out += (out.empty() ? "" : ", ") + it->second + ":" + item.substr(colon + 1);
        }
      return out;
    }
  } // namespace

  void RayleighTaylorSetup::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    prm.declare_entry("Dimension", "2", Patterns::Integer(2, 3),
                      "[-] 2: the vertical x-z plane; 3: a slab of Depth along y between front and back walls.");
    prm.declare_entry("Width", "0.2", Patterns::Double(1e-9, 1e9), "[m] Box width l_x (thesis: 0.2).");
    prm.declare_entry("Depth", "0.01", Patterns::Double(1e-9, 1e9), "[m] 3D only: slab thickness l_y (thesis: 0.01).");
    prm.declare_entry("Heavy layer height", "0.1", Patterns::Double(1e-9, 1e9),
                      "[m] The heavy medium's layer, on top (thesis: 0.1).");
    prm.declare_entry("Light layer height", "0.1", Patterns::Double(1e-9, 1e9),
                      "[m] The light medium's layer, at the bottom (thesis: 0.1); the interface starts at this height.");
    // The names before they agreed with dem_fingering's.
    prm.declare_alias("Heavy layer height", "Heavy layer thickness", true);
    prm.declare_alias("Light layer height", "Light layer thickness", true);
    prm.declare_entry("Coarse cells", "10, 10", Patterns::List(Patterns::Integer(1, 100000), 2, 3),
                      "[-] Coarse mesh cells per axis: 'nx, nz' in 2D, 'nx, ny, nz' in 3D (level 0 of the refinement).");
    prm.declare_entry("Mesh file", "", Patterns::Anything(),
                      "[-] Gmsh 2.2 coarse mesh of the box instead (relative to the parameter file that sets it); boundary ids "
                      "0..2dim-1 as for the box: 0 left, 1 right, then bottom/top (2D) or front/back, bottom/top (3D).");
    prm.declare_entry("Boundary conditions", "left: free slip, right: free slip, bottom: no slip, top: free slip, "
                                             "front: no slip, back: no slip",
                      Patterns::Anything(),
                      "[-] One condition per side: no slip, free slip, periodic (left and right together), or "
                      "traction free (lets material leave: not for closed beds). front/back are read in 3D only.");
    prm.declare_entry("Minimum pressure", "1e-3", Patterns::Double(1e-300, 1e12),
                      "[Pa] Pressure floor P_min of the laws: P = max(p, P_min) (keeps mu(I) finite where the "
                      "contact pressure vanishes).");
    prm.declare_entry("Output interval", "0.1", Patterns::Double(1e-12, 1e12),
                      "[s] The interface, its spectrum and the yield parameter are sampled at multiples of this time "
                      "(the time steps land on them).");
    prm.declare_entry("Field output interval", "1", Patterns::Double(0, 1e12),
                      "[s] ParaView fields (rayleigh-taylor.pvd) every this long, and at the start and the end; 0: "
                      "start and end only.");
    prm.declare_entry("Interface samples", "0", Patterns::Integer(0, 100000),
                      "[-] Sampling points of the phase across the width (the interface's x grid); the vertical "
                      "spacing is the same. 0: two per finest cell (at least 64).");
    prm.declare_entry("Spectrum from", "contour", Patterns::Selection("contour|equivalent height"),
                      "[-] What the spectrum A(k, t) transforms: the 0.5 contour z(x) (first crossing from below), or "
                      "the equivalent height z_top - integral of c dz of every column, which equals the interface "
                      "displacement exactly for any interface width (the measure for linear growth rates; not the "
                      "contour once fingers fold).");
    declare_fingering_fit_parameters(prm);
    prm.declare_entry("Seeded wavelength", "0", Patterns::Double(0, 1e12),
                      "[m] > 0: summary.json reports the growth rate of the box mode nearest to this wavelength "
                      "and its error against the linear theory (validation runs).");
    prm.declare_entry("Wall margin", "0", Patterns::Double(0, 1e9),
                      "[m] Columns closer than this to a side wall are left out of the interface analysis.");
    prm.declare_entry("Spectrum basis", "auto", Patterns::Selection("auto|cosine|fourier"),
                      "[-] auto: fourier with periodic sides, cosine between walls (the walls' eigenmodes).");
    prm.declare_entry("Snapshots", "6", Patterns::Integer(1, 100),
                      "[-] Interface snapshots in rayleigh-taylor-interface.png, evenly spaced in time.");
    prm.declare_entry("Theory modes", "24", Patterns::Integer(1, 10000),
                      "[-] Box modes (m = 1..this) for which the linear theory's growth rate is evaluated.");
    prm.leave_subsection();

    prm.enter_subsection("Initial interface");
    prm.declare_entry("Function", "", Patterns::Anything(),
                      "[m] Height z = f(x) of the interface (f(x, y) in 3D), a muparser expression with pi, e.g. "
                      "'0.1 + 0.002*cos(2*pi*x/0.2)'; empty: flat at Light layer height.");
    prm.declare_entry("Width", "0", Patterns::Double(0, 1e9),
                      "[m] Initial interface width w: c = (1 + tanh((z - f)/w))/2; 0: sharp (one cell).");
    prm.declare_entry("Random amplitude", "0", Patterns::Double(0, 1e9),
                      "[m] RMS height of random multimode noise added to f (0: none).");
    prm.declare_entry("Random modes", "16", Patterns::Integer(1, 100000),
                      "[-] The noise uses the box's modes 1..this (cosines between walls, random phases if periodic), "
                      "Gaussian amplitudes (a flat spectrum).");
    prm.declare_entry("Random seed", "1", Patterns::Integer(0, 1 << 30), "[-] Seed of the noise.");
    prm.declare_entry("Profile file", "", Patterns::Anything(),
                      "[-] A CSV with columns x_m and z_m (and time_s: the rows of its first time are read), e.g. "
                      "the interface.csv of a dem_fingering run of the same width: that interface, less its mean "
                      "height, is added to f, as its cosine modes between the walls down to the wavelength of four "
                      "finest cells (a particle interface's grain noise is not kept); empty: none.");
    prm.declare_entry("Random spectrum", "gaussian", Patterns::Selection("gaussian|flat"),
                      "[-] gaussian: independent Gaussian amplitudes; flat: every mode the same amplitude with a "
                      "random sign (walls) or phase (periodic), so the mode that dominates later is the fastest "
                      "growing one.");
    prm.leave_subsection();

    declare_medium(prm, "Heavy medium", "6000", "0.00116", "heavy (upper)");
    declare_medium(prm, "Light medium", "2500", "0.0017", "light (lower)");

    prm.enter_subsection("Mixing");
    prm.declare_entry("Viscosity", "arithmetic", Patterns::Selection("arithmetic|harmonic|geometric"),
                      "[-] Mixing rule of the two viscosities across the interface.");
    prm.declare_entry("Density", "arithmetic", Patterns::Selection("arithmetic|harmonic|geometric"),
                      "[-] Mixing rule of the two bulk densities (and net weights).");
    prm.leave_subsection();

    declare_yield_criterion_parameters(prm);

    prm.enter_subsection("Phase field");
    prm.declare_entry("Entropy viscosity beta", "0.052", Patterns::Double(0, 10),
                      "[-] beta of the first-order artificial viscosity beta h |u| (ASPECT's default).");
    prm.declare_entry("Entropy viscosity c_R", "0.11", Patterns::Double(0, 100),
                      "[-] c_R of the entropy viscosity c_R h^2 |R_E| / |E - mean E| (ASPECT's default).");
    prm.declare_entry("Solver tolerance", "1e-12", Patterns::Double(1e-16, 1e-2),
                      "[-] GMRES tolerance of the advection solve, relative to the right-hand side.");
    prm.leave_subsection();

    prm.enter_subsection("Adaptive refinement");
    prm.declare_entry("Enabled", "true", Patterns::Bool(), "[-] Refine at the interface, coarsen away from it.");
    prm.declare_entry("Interval", "5", Patterns::Integer(1, 1000000), "[steps] Adapt the mesh every this many steps.");
    prm.declare_entry("Minimum level", "0", Patterns::Integer(0, 20),
                      "[-] Coarsest level (refinements of the coarse mesh); the whole box has at least this.");
    prm.declare_entry("Maximum level", "3", Patterns::Integer(0, 20),
                      "[-] Finest level, used in the interface band (without adaptivity: the uniform level).");
    prm.declare_entry("Refinement threshold", "0.05", Patterns::Double(1e-9, 0.999),
                      "[-] A cell is in the interface band if the phase varies by more than this across it (or "
                      "across a cell that shares a vertex with it).");
    prm.leave_subsection();

    fluidization::FluidizationModel::declare_parameters(prm);
    continuum::DarcyGasParameters::declare_solver_parameters(prm);
    continuum::StokesParameters::declare_parameters(prm);
    continuum::TimeSteppingParameters::declare_parameters(prm);
  }

  void RayleighTaylorSetup::parse_parameters(ParameterHandler &prm)
  {
    parse_box(prm);
    parse_initial_interface(prm);
    parse_media_and_gas(prm);
    parse_solvers(prm);
    check_consistency();
    // Builds the material once, so that its checks run before anything is written.
    (void)make_material<2>();
  }

  void RayleighTaylorSetup::parse_box(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    dimension       = prm.get_integer("Dimension");
    width           = prm.get_double("Width");
    depth           = prm.get_double("Depth");
    heavy_thickness = prm.get_double("Heavy layer height");
    light_thickness = prm.get_double("Light layer height");
    coarse_cells.clear();
    for (const int n : dealii::Utilities::string_to_int(dealii::Utilities::split_string_list(prm.get("Coarse cells"))))
      coarse_cells.push_back(n);
    mesh_file = prm.get("Mesh file");
    if (!mesh_file.empty())
      mesh_file = input_file_path(mesh_file, std::string(section) + "/Mesh file").string();
    boundary_text          = prm.get("Boundary conditions");
    minimum_pressure       = prm.get_double("Minimum pressure");
    output_interval        = prm.get_double("Output interval");
    field_interval         = prm.get_double("Field output interval");
    interface_samples      = prm.get_integer("Interface samples");
    spectrum_from_contour  = prm.get("Spectrum from") == "contour";
    fit                    = parse_fingering_fit_parameters(prm);
    seeded_wavelength      = prm.get_double("Seeded wavelength");
    wall_margin            = prm.get_double("Wall margin");
    spectrum_basis         = prm.get("Spectrum basis");
    snapshots              = prm.get_integer("Snapshots");
    theory_modes           = prm.get_integer("Theory modes");
    prm.leave_subsection();
    if (coarse_cells.size() != dimension)
      throw InputError(std::string(section) + "/Coarse cells: needs " + std::to_string(dimension) +
                       " numbers for Dimension = " + std::to_string(dimension) + ", got " +
                       std::to_string(coarse_cells.size()));
    boundary_conditions = continuum::parse_boundary_conditions(side_names_to_ids(boundary_text, dimension), dimension,
                                                               std::string(section) + "/Boundary conditions");
    if (boundary_conditions.at(2 * dimension - 1).kind == continuum::BoundaryKind::periodic ||
        boundary_conditions.at(2 * dimension - 2).kind == continuum::BoundaryKind::periodic)
      throw InputError(std::string(section) + "/Boundary conditions: '" + boundary_text +
                       "': bottom and top cannot be periodic (gravity is along them; periodic is for the sides)");
    if (2 * wall_margin >= width)
      throw InputError(std::string(section) + "/Wall margin: must be < Width/2 (" + std::to_string(width / 2) +
                       " m), got " + std::to_string(wall_margin));
  }

  void RayleighTaylorSetup::parse_initial_interface(ParameterHandler &prm)
  {
    prm.enter_subsection("Initial interface");
    interface_function = prm.get("Function");
    interface_width    = prm.get_double("Width");
    random_amplitude   = prm.get_double("Random amplitude");
    random_modes       = prm.get_integer("Random modes");
    random_seed        = prm.get_integer("Random seed");
    random_flat        = prm.get("Random spectrum") == "flat";
    profile_file       = prm.get("Profile file");
    prm.leave_subsection();
    if (!profile_file.empty())
      read_profile_file();
  }

  void RayleighTaylorSetup::parse_media_and_gas(ParameterHandler &prm)
  {
    heavy = parse_medium(prm, "Heavy medium");
    light = parse_medium(prm, "Light medium");
    prm.enter_subsection("Mixing");
    viscosity_mixing = continuum::mixing_rule_from_string(prm.get("Viscosity"), "Mixing/Viscosity");
    density_mixing   = continuum::mixing_rule_from_string(prm.get("Density"), "Mixing/Density");
    prm.leave_subsection();

    const YieldCriterionParameters yield = parse_yield_criterion_parameters(prm);
    yield_critical      = yield.critical_value;
    yield_mu_s_from_law = !yield.static_friction;
    yield_mu_s          = yield.static_friction_or(heavy.static_friction.value_or(thesis_static_friction));

    fluidization.parse_parameters(prm);
    gas_solver.parse_solver_parameters(prm);
    fluidization.resolve_superficial_velocity({heavy.grain_diameter, heavy.particle_density, heavy.solid_fraction});
    if (darcy_gas() && fluidization.model != fluidization::Model::drag)
      throw InputError("Fluidization/Gas flow = darcy: the gas' pressure carries the weight through the same "
                       "Koch-Hill drag, so Fluidization/Model must be drag (got " +
                       fluidization::to_string(fluidization.model) + ")");
    if (darcy_gas() && fluidization.motion_drag == fluidization::MotionDrag::koch_hill)
      throw InputError("Fluidization/Drag on grain motion = koch-hill is the column gas' response to the grains' "
                       "motion; with Gas flow = darcy the gas pressure solve gives it (it moves with a solenoidal "
                       "motion of the grains): set Drag on grain motion = none");
    if (darcy_gas() && !(fluidization.superficial_velocity > 0))
      throw InputError("Fluidization/Gas flow = darcy needs Superficial velocity > 0 m/s");
    support = fluidization.support_fractions({heavy.grain_diameter, heavy.particle_density, heavy.solid_fraction},
                                             {light.grain_diameter, light.particle_density, light.solid_fraction});
  }

  void RayleighTaylorSetup::parse_solvers(ParameterHandler &prm)
  {
    prm.enter_subsection("Phase field");
    two_phase.entropy_beta           = prm.get_double("Entropy viscosity beta");
    two_phase.entropy_c_R            = prm.get_double("Entropy viscosity c_R");
    two_phase.phase_solver_tolerance = prm.get_double("Solver tolerance");
    prm.leave_subsection();
    prm.enter_subsection("Adaptive refinement");
    two_phase.adaptive             = prm.get_bool("Enabled");
    two_phase.adapt_interval       = prm.get_integer("Interval");
    two_phase.minimum_level        = prm.get_integer("Minimum level");
    two_phase.maximum_level        = prm.get_integer("Maximum level");
    two_phase.refinement_threshold = prm.get_double("Refinement threshold");
    prm.leave_subsection();
    if (!two_phase.adaptive)
      two_phase.minimum_level = two_phase.maximum_level; // uniform at the finest level

    stokes.parse_parameters(prm);
    stepping.parse_parameters(prm);
    // A vibrated box: every step resolves the period.
    const double vibration_step = fluidization.vibration_time_step();
    if (stepping.minimum_time_step > vibration_step)
      throw InputError("Time stepping/Minimum time step = " + std::to_string(stepping.minimum_time_step) +
                       " s cannot resolve the vibration: Fluidization/Vibration steps per period = " +
                       std::to_string(fluidization.vibration_steps_per_period) + " at " +
                       std::to_string(fluidization.vibration_frequency) + " Hz needs steps <= " +
                       std::to_string(vibration_step) + " s");
    stepping.maximum_time_step = std::min(stepping.maximum_time_step, vibration_step);
    stepping.initial_time_step = std::min(stepping.initial_time_step, vibration_step);
  }

  void RayleighTaylorSetup::check_consistency() const
  {
    two_phase.validate(stepping);
    if (output_interval > stepping.end_time)
      throw InputError(std::string(section) + "/Output interval: must be <= Time stepping/End time (" +
                       std::to_string(stepping.end_time) + " s), got " + std::to_string(output_interval));
    const double n_out = stepping.end_time / output_interval;
    if (n_out > 1e6)
      throw InputError(std::string(section) + "/Output interval: End time / Output interval = " +
                       std::to_string(n_out) + " samples; at most 1e6");
    // The layers and the initial interface against the mesh the run will have.
    for (const auto &[thickness, entry] : {std::pair{heavy_thickness, "Heavy layer height"},
                                           std::pair{light_thickness, "Light layer height"}})
      if (thickness < 2 * finest_cell_height())
        throw InputError(std::string(section) + "/" + entry + " = " + number(thickness) +
                         " m: thinner than two of the finest cells (" + number(2 * finest_cell_height()) +
                         " m), the mesh cannot hold the layer");
    check_initial_interface();
  }

  namespace
  {
    // A comma outside parentheses: muparser takes "0.1,0.2" as two results
    // and the parser keeps one of them without a word.
    bool has_top_level_comma(const std::string &f)
    {
      int depth = 0;
      for (const char ch : f)
        {
          depth += ch == '(' ? 1 : ch == ')' ? -1 : 0;
          if (ch == ',' && depth == 0)
            return true;
        }
      return false;
    }

    // The variable y as a token (not inside a name such as "my" or "y2").
    bool uses_variable_y(const std::string &f)
    {
      for (std::size_t i = 0; i < f.size(); ++i)
        if (f[i] == 'y' && (i == 0 || !(std::isalnum((unsigned char)f[i - 1]) || f[i - 1] == '_')) &&
            (i + 1 == f.size() || !(std::isalnum((unsigned char)f[i + 1]) || f[i + 1] == '_')))
          return true;
      return false;
    }
  } // namespace

  double RayleighTaylorSetup::finest_cell_height() const
  {
    const double levels = std::pow(2.0, two_phase.adaptive ? two_phase.maximum_level : two_phase.minimum_level);
    return height() / (coarse_cells.back() * levels);
  }

  double RayleighTaylorSetup::finest_cell_width() const
  {
    const double levels = std::pow(2.0, two_phase.adaptive ? two_phase.maximum_level : two_phase.minimum_level);
    return width / (coarse_cells.front() * levels);
  }

  void RayleighTaylorSetup::check_initial_interface() const
  {
    const std::string entry = "Initial interface/Function";
    if (has_top_level_comma(interface_function))
      throw InputError(entry + ": '" + interface_function +
                       "' is a list, not one expression (a comma outside parentheses); give z = f(x" +
                       (dimension == 3 ? ", y" : "") + ")");
    if (dimension == 2 && uses_variable_y(interface_function))
      throw InputError(entry + ": '" + interface_function +
                       "' uses y, which a 2D box does not have (Rayleigh-Taylor/Dimension = 2): z = f(x)");
    // Every sampled height inside the box, strictly: a layer of zero
    // thickness somewhere is no Rayleigh-Taylor bed (and NaN is no height).
    std::function<double(double, double)> shape;
    double                                lowest = height(), highest = 0;
    try
      {
        if (!profile_x.empty() && periodic_sides())
          throw InputError("Initial interface/Profile file: the profile is read as cosine modes between walls; "
                           "the box's sides are periodic");
        shape = interface_shape();
        for (int i = 0; i <= 200; ++i)
          for (int j = 0; j <= (dimension == 3 ? 20 : 0); ++j)
            {
              const double z = shape(width * i / 200.0, dimension == 3 ? depth * j / 20.0 : 0.0);
              if (!std::isfinite(z))
                throw InputError(entry + ": '" + interface_function + "' is not a finite height at x = " +
                                 number(width * i / 200.0) + " m (" + number(z) + ")");
              lowest = std::min(lowest, z), highest = std::max(highest, z);
            }
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw InputError(entry + ": '" + interface_function + "' is not a valid expression in x" +
                         (dimension == 3 ? ", y" : "") + ": " + clean_exception_message(e));
      }
    if (!(lowest > 0 && highest < height()))
      {
        const std::string what = random_amplitude > 0 ? (interface_function.empty() ?
                                                           "Initial interface/Random amplitude" :
                                                           "Initial interface/Function and Random amplitude") :
                                                        entry;
        throw InputError(what + ": the initial interface (noise included) spans z = " + number(lowest) + " to " +
                         number(highest) + " m, outside the box (0, " + number(height()) +
                         ") m: both layers must have a positive thickness everywhere");
      }
    // The noise must be representable on the finest mesh: its shortest
    // wave over at least four of the finest cells.
    if (random_amplitude > 0 && shortest_seeded_wavelength() < 4 * finest_cell_width())
      throw InputError("Initial interface/Random modes = " + std::to_string(random_modes) +
                       ": the shortest seeded wavelength " + number(shortest_seeded_wavelength()) +
                       " m is below four of the finest cells (" + number(4 * finest_cell_width()) +
                       " m); at most " + std::to_string(unsigned((periodic_sides() ? 1.0 : 2.0) * width /
                                                                  (4 * finest_cell_width()))) +
                       " modes on this mesh");
  }

  bool RayleighTaylorSetup::periodic_sides() const
  {
    return boundary_conditions.at(0).kind == continuum::BoundaryKind::periodic;
  }

  continuum::BoxGeometry RayleighTaylorSetup::geometry() const
  {
    continuum::BoxGeometry g;
    g.lower.assign(dimension, 0.0);
    g.upper = dimension == 2 ? std::vector<double>{width, height()} : std::vector<double>{width, depth, height()};
    g.repetitions = coarse_cells;
    g.mesh_file   = mesh_file;
    return g;
  }

  double RayleighTaylorSetup::net_weight(const RtMedium &m, double s) const
  {
    return (1 - s) * m.bulk_density() * fluidization.gravity;
  }

  fluidization::DragFriction RayleighTaylorSetup::drag(const bool heavy_medium) const
  {
    const RtMedium &m = heavy_medium ? heavy : light;
    return fluidization.drag_friction({m.grain_diameter, m.particle_density, m.solid_fraction}, heavy_medium);
  }

  template <int dim>
  std::shared_ptr<continuum::TwoPhaseMaterial<dim>> RayleighTaylorSetup::make_material() const
  {
    typename continuum::TwoPhaseMaterial<dim>::Parameters p;
    const auto medium = [this](const RtMedium &m, double s, bool heavy_medium) {
      continuum::Medium c;
      c.law              = m.law;
      c.bulk_density     = m.bulk_density();
      c.support_fraction = darcy_gas() ? 0.0 : s; // darcy: the gas' pressure carries the weight
      c.grain_diameter   = m.grain_diameter;
      c.particle_density = m.particle_density;
      const fluidization::DragFriction beta = drag(heavy_medium);
      c.drag_lateral     = beta.lateral;
      c.drag_vertical    = beta.vertical;
      return c;
    };
    p.heavy                = medium(heavy, support.heavy, true);
    p.light                = medium(light, support.light, false);
    p.gravity[dim - 1]     = -fluidization.gravity;
    p.viscosity_mixing     = viscosity_mixing;
    p.density_mixing       = density_mixing;
    p.minimum_pressure     = law_pressure_floor();
    p.vibration_amplitude  = fluidization.vibration_amplitude;
    p.vibration_frequency  = fluidization.vibration_frequency;
    return std::make_shared<continuum::TwoPhaseMaterial<dim>>(p);
  }

  double RayleighTaylorSetup::law_pressure_floor() const
  {
    return std::max(minimum_pressure, fluidization.agitation_pressure(
                                        {heavy.grain_diameter, heavy.particle_density, heavy.solid_fraction}));
  }

  continuum::DarcyGasParameters RayleighTaylorSetup::darcy_gas_parameters() const
  {
    continuum::DarcyGasParameters p = gas_solver;
    const auto medium = [this](const RtMedium &m) {
      const fluidization::DragCoefficients k =
        fluidization::koch_hill_coefficients(m.grain_diameter, m.solid_fraction, fluidization.gas);
      return continuum::DarcyGasMedium{m.solid_fraction, k.a, k.b};
    };
    p.heavy                = medium(heavy);
    p.light                = medium(light);
    p.superficial_velocity = fluidization.superficial_velocity;
    p.gas_density          = fluidization.gas.density;
    p.gravity              = fluidization.gravity;
    return p;
  }

  double RayleighTaylorSetup::column_floor_pressure() const
  {
    // Each layer: the drag per bulk volume φ (a + b w) w / ε at w = U/ε, and the gas' own weight.
    const auto layer = [this](const RtMedium &m, double thickness) {
      const double eps = 1 - m.solid_fraction, w = fluidization.superficial_velocity / eps;
      const double per_volume =
        fluidization::koch_hill_drag_per_volume(m.grain_diameter, m.solid_fraction, w, fluidization.gas);
      return thickness * (m.solid_fraction * per_volume / eps + fluidization.gas.density * fluidization.gravity);
    };
    return layer(heavy, heavy_thickness) + layer(light, light_thickness);
  }

  double RayleighTaylorSetup::shortest_seeded_wavelength() const
  {
    if (!(random_amplitude > 0))
      return 0;
    return (periodic_sides() ? 1.0 : 2.0) * width / random_modes;
  }

  void RayleighTaylorSetup::read_profile_file()
  {
    const std::string entry = "Initial interface/Profile file";
    const auto        file  = input_file_path(profile_file, entry);
    const io::Table t = [&] {
      try
        {
          return io::Table::read_csv(file);
        }
      catch (const std::exception &e)
        {
          throw InputError(entry + ": " + file.string() + ": " + e.what());
        }
    }();
    const auto &names = t.column_names();
    const auto  has   = [&](const char *c) { return std::find(names.begin(), names.end(), c) != names.end(); };
    if (!has("x_m") || !has("z_m"))
      throw InputError(entry + ": " + file.string() + " has no x_m and z_m columns");
    const std::vector<double> x = t.column("x_m"), z = t.column("z_m");
    const std::vector<double> time = has("time_s") ? t.column("time_s") : std::vector<double>(x.size(), 0.0);
    profile_x.clear(), profile_z.clear();
    for (std::size_t i = 0; i < x.size(); ++i)
      if (time[i] == time.front())
        {
          if (!(x[i] >= 0 && x[i] <= width) || !std::isfinite(z[i]))
            throw InputError(entry + ": " + file.string() + " row " + std::to_string(i + 2) + ": x = " + number(x[i]) +
                             " m, z = " + number(z[i]) + " m; x must lie in [0, Width = " + number(width) +
                             "] m and z be finite");
          profile_x.push_back(x[i]), profile_z.push_back(z[i]);
        }
    if (profile_x.size() < 4)
      throw InputError(entry + ": " + file.string() + " holds " + std::to_string(profile_x.size()) +
                       " points at its first time; at least 4 needed");
  }

  std::vector<double> RayleighTaylorSetup::profile_modes() const
  {
    // The modes the mesh resolves: four of its finest cells per half wavelength.
    const auto modes = static_cast<unsigned int>(2 * width / (4 * finest_cell_width()));
    return analysis::profile_cosine_modes(profile_x, profile_z, width, modes);
  }

  std::function<double(double, double)> RayleighTaylorSetup::interface_shape() const
  {
    std::shared_ptr<dealii::FunctionParser<2>> parser;
    if (!interface_function.empty())
      {
        parser = std::make_shared<dealii::FunctionParser<2>>(1);
        parser->initialize("x,y", interface_function, {{"pi", M_PI}});
      }
    // Noise: the box's own modes (cosines keep the walls' symmetry;
    // periodic sides get random phases).
    analysis::InterfaceModes noise;
    if (random_amplitude > 0)
      noise = analysis::random_interface_modes(random_modes, random_amplitude, random_flat, periodic_sides(),
                                               random_seed);
    const std::vector<double> a = noise.amplitude, phase = noise.phase;
    const double h0 = interface_height(), L = width;
    const bool   periodic = periodic_sides();
    const std::vector<double> b = profile_modes();
    return [parser, a, phase, b, h0, L, periodic](double x, double y) {
      double z = parser ? parser->value(dealii::Point<2>(x, y)) : h0;
      for (std::size_t m = 0; m < a.size(); ++m)
        z += a[m] * std::cos((periodic ? 2.0 : 1.0) * M_PI * (m + 1) * x / L + phase[m]);
      for (std::size_t m = 0; m < b.size(); ++m)
        z += b[m] * std::cos(M_PI * (m + 1) * x / L);
      return z;
    };
  }

  RtPrediction RayleighTaylorSetup::predict() const
  {
    RtPrediction r;
    if (!heavy.newtonian_viscosity || !light.newtonian_viscosity)
      {
        r.why_not = "the linear theory needs two Newtonian media (Law = " + heavy.law_name + " / " + light.law_name + ")";
        return r;
      }
    const fluidization::SupportFractions s = driving_support();
    const double dw = net_weight(heavy, s.heavy) - net_weight(light, s.light);
    const double dr = heavy.bulk_density() - light.bulk_density();
    if (!(dr > 0) || !(dw > 0))
      {
        r.why_not = "the configuration is not Rayleigh-Taylor unstable (heavy net weight not above light)";
        return r;
      }
    stability::LayeredProblem lp;
    lp.media.rho_H = heavy.bulk_density(), lp.media.rho_L = light.bulk_density(), lp.media.phi = 1.0;
    lp.media.eta_H = *heavy.newtonian_viscosity, lp.media.eta_L = *light.newtonian_viscosity;
    lp.media.g     = dw / dr; // the net-weight difference is what drives (and only it)
    r.driving_gravity = lp.media.g;
    const auto wall = [&](unsigned int id) {
      return boundary_conditions.at(id).kind == continuum::BoundaryKind::no_slip ? stability::Wall::no_slip :
                                                                                  stability::Wall::free_slip;
    };
    const unsigned int top = 2 * dimension - 1, bottom = 2 * dimension - 2;
    // The gas' drag, across and along gravity, and the container's vibration.
    const fluidization::DragFriction beta_H = drag(true), beta_L = drag(false);
    lp.heavy   = {heavy_thickness, wall(top), beta_H.lateral, beta_H.vertical};
    lp.light   = {light_thickness, wall(bottom), beta_L.lateral, beta_L.vertical};
    lp.inertia = stepping.inertia ? stability::Inertia::included : stability::Inertia::creeping_flow;
    for (unsigned int m = 1; m <= theory_modes; ++m)
      {
        const double k = periodic_sides() ? m / width : m / (2 * width);
        // Vibrated: the Floquet exponent (in creeping flow the same as the
        // unvibrated rate, which the modulation averages to).
        const bool   floquet = fluidization.vibration_amplitude > 0 && lp.inertia == stability::Inertia::included;
        const double n       = floquet ? stability::floquet_exponent(lp, 2 * M_PI * k,
                                                                     {fluidization.vibration_amplitude,
                                                                      fluidization.vibration_frequency})
                                           .exponent :
                                         stability::growth_rate_layered(lp, 2 * M_PI * k);
        r.k_per_m.push_back(k);
        r.n_per_s.push_back(n);
        if (n > r.n_c_per_s)
          r.n_c_per_s = n, r.k_c_per_m = k;
      }
    r.available = true;
    return r;
  }

  template std::shared_ptr<continuum::TwoPhaseMaterial<2>> RayleighTaylorSetup::make_material<2>() const;
  template std::shared_ptr<continuum::TwoPhaseMaterial<3>> RayleighTaylorSetup::make_material<3>() const;
} // namespace granular
