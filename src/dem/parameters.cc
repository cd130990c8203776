// The only DEM file that includes deal.II: parameter declaration and parsing.
#include <granular/dem/contact_registry.h>
#include <granular/dem/parameters.h>
#include <granular/core/errors.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <atomic>
#include <iostream>
#include <sstream>
#include <thread>

namespace granular::dem
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace
  {
    /// `requested`, at most the machine's cores (once per process a warning
    /// when it caps).
    unsigned capped_threads(unsigned requested)
    {
      const unsigned cores = std::thread::hardware_concurrency();
      if (cores == 0 || requested <= cores)
        return requested;
      static std::atomic<bool> warned{false};
      if (!warned.exchange(true))
        std::cerr << "granular: warning: DEM/Threads = " << requested << " is more than the " << cores
                  << " cores of this machine; using " << cores << std::endl;
      return cores;
    }

    /// [s] Shortest fixed Time step accepted (the messages say 1e-10).
    constexpr double minimum_time_step = 1e-10;

    void declare_contact(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Normal model", "hertz/material", Selection(model_selection("normal")),
                        "[-] Normal elastic law: hooke (k_n, thesis Eq. 2.3), hertz (K_n, Table 2.1 "
                        "HSD), hertz/material (4/3 Y* sqrt(R*), Eq. 2.6). Default: LIGGGHTS case.");
      prm.declare_entry("Damping model", "hertz/liggghts", Selection(model_selection("damping")),
                        "[-] Normal damping: none, linear (2 gamma_n sqrt(m*), Eq. 2.10), restitution "
                        "(exact e for hooke, Eq. 2.4), hertz/liggghts (exact e for Hertz).");
      prm.declare_entry("Tangential model", "mindlin", Selection(model_selection("tangential")),
                        "[-] Tangential spring with history: none, linear_history (k_t, gamma_t, "
                        "Eq. 2.12), mindlin (8 G* sqrt(R* delta), Eq. 2.13).");
      prm.declare_entry("Friction model", "coulomb", Selection(model_selection("friction")),
                        "[-] Tangential force limit: coulomb (mu |F_n|, Eq. 2.14).");
      prm.declare_entry("Normal stiffness", "6.41e4", Double(0, 1e12),
                        "[N/m] k_n of the hooke model. Default: thesis Table 2.1 / Table 5.1.");
      prm.declare_entry("Hertz normal stiffness", "1.83e7", Double(0, 1e15),
                        "[N/m^1.5] K_n of the hertz model. Default: thesis Table 2.1 (HSD).");
      prm.declare_entry("Tangential stiffness", "18314.29", Double(0, 1e12),
                        "[N/m] k_t of linear_history. Default: 2/7 k_n (Table 2.1, Silbert 2001).");
      prm.declare_entry("Normal damping", "0", Double(0, 1e6),
                        "[kg^0.5/s] gamma_n of the linear damping model, F = 2 gamma_n sqrt(m*) "
                        "v_n (Eq. 2.10). Default 0; Table 2.1 gives 62.74 (see docs on its units).");
      prm.declare_entry("Tangential damping", "0", Double(0, 1e6),
                        "[kg^0.5/s] gamma_t of linear_history (Eq. 2.12). Default: 0 (Table 2.1).");
    }

    void declare_integration(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Time step", "0", Double(0, 1),
                        "[s] Fixed time step, 0 or at least 1e-10; 0 = automatic from the stiffest "
                        "contact.");
      prm.declare_entry("Time step fraction", "0.02", Double(1e-6, 0.2),
                        "[-] Automatic dt = fraction x shortest contact time; the thesis bound "
                        "2 pi sqrt(m/k_n)/10 is a fraction of 0.2.");
      prm.declare_entry("Characteristic velocity", "1", Double(1e-6, 1e4),
                        "[m/s] Impact speed at which the Hertz contact time is evaluated.");
      prm.declare_entry("Skin", "1e-3", Double(1e-12, 1),
                        "[m] Verlet skin; default 1 mm as in the LIGGGHTS reference case.");
      prm.declare_entry("Threads", "1", Integer(1, 256),
                        "[-] Number of std::threads; more than the machine's cores "
                        "(std::thread::hardware_concurrency) are capped at them with a warning, since "
                        "threads beyond the cores only wait for each other (256 on 2 cores crawled). "
                        "Same results with any number.");
      prm.declare_entry("Prefetch", "auto", Selection("auto|on|off"),
                        "[-] Whether the force pass prefetches the particles of the pairs ahead: "
                        "auto = when a step streams more than 64 MiB (about 2e5 spheres), where it "
                        "is 10-15 % faster; below, it costs a few per cent. Same results either way.");
      prm.declare_entry("Rotation", "true", Bool(), "[-] Integrate angular velocities.");
      prm.declare_entry("Dimension", "3", Integer(2, 3),
                        "[-] 3, or 2 for particles confined to the plane z = 0 (LIGGGHTS enforce2d); "
                        "see Two-dimensional particles.");
      prm.declare_entry("Two-dimensional particles", "spheres", Selection("spheres|disks"),
                        "[-] With Dimension = 2: spheres (m = 4/3 rho pi r^3, I = 2/5 m r^2, as "
                        "LIGGGHTS enforce2d) or disks (m = rho pi r^2 t, I = 1/2 m r^2, as LAMMPS "
                        "density/disc with nve/sphere disc).");
      prm.declare_entry("Disk thickness", "5e-3", Double(1e-9, 1e3),
                        "[m] Thickness t of the disks (the width of a Hele-Shaw-like cell); all "
                        "disks share it. LAMMPS' convention is t = 1 length unit.");
      prm.declare_entry("Gravity", "0, 0, -9.81", List(Double(-1e4, 1e4), 3, 3),
                        "[m/s^2] Gravity vector (tilt it for chutes).");
      prm.declare_entry("Lees-Edwards", "false", Bool(),
                        "[-] Lees-Edwards sheared periodic images across the gradient faces (LAMMPS "
                        "fix deform remap v convention: the upper image moves with +gamma_dot L_g "
                        "along the shear direction). The domain must be periodic in both directions.");
      prm.declare_entry("Shear rate", "0", Double(-1e6, 1e6),
                        "[1/s] Imposed shear rate gamma_dot = du_s/dx_g of the Lees-Edwards images.");
      prm.declare_entry("Shear direction", "x", Selection("x|y|z"),
                        "[-] Flow direction s of the Lees-Edwards shear.");
      prm.declare_entry("Gradient direction", "z", Selection("x|y|z"),
                        "[-] Velocity-gradient direction g of the Lees-Edwards shear (not s).");
      prm.declare_entry("Maximum overlap fraction", "0.25", Double(1e-6, 1),
                        "[-] Overlap / smaller radius above which the run fails.");
      prm.declare_entry("Maximum speed", "0", Double(0, 1e8),
                        "[m/s] Speed above which the run fails; 0 = 0.2 r_min/dt.");
      prm.declare_entry("Number of species", "1", Integer(1, DemParameters::max_species),
                        "[-] Number of 'Species i' subsections used.");
    }

    void declare_species(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Density", "2500", Double(1e-6, 1e6),
                        "[kg/m^3] Particle density. Default: glass, thesis Table 5.1.");
      prm.declare_entry("Young's modulus", "5e7", Double(1, 1e13),
                        "[Pa] E. Default: the LIGGGHTS reference case (bench/liggghts/deck, docs/bench/liggghts.md).");
      prm.declare_entry("Poisson's ratio", "0.3", Double(-0.99, 0.4999),
                        "[-] nu. Default: LIGGGHTS reference case.");
      prm.declare_entry("Restitution", "0.88", Double(1e-3, 1),
                        "[-] Coefficient of restitution e. Default: thesis Table 2.1.");
      prm.declare_entry("Friction", "0.5", Double(0, 10),
                        "[-] Sliding friction mu. Default: thesis Table 2.1.");
      prm.declare_entry("Diameter", "5e-3", Double(1e-9, 10),
                        "[m] Mean diameter. Default: thesis Table 5.1.");
      prm.declare_entry("Polydispersity", "0", Double(0, 0.9),
                        "[-] Diameters uniform in d(1 +- p); the thesis uses 0.1.");
    }
  } // namespace

  void DemParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("DEM");
    declare_contact(prm);
    declare_integration(prm);
    for (int s = 1; s <= max_species; ++s)
      {
        prm.enter_subsection("Species " + std::to_string(s));
        declare_species(prm);
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void DemParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("DEM");
    model = {prm.get("Normal model"), prm.get("Damping model"), prm.get("Tangential model"),
             prm.get("Friction model")};
    springs.k_n     = prm.get_double("Normal stiffness");
    springs.K_n     = prm.get_double("Hertz normal stiffness");
    springs.k_t     = prm.get_double("Tangential stiffness");
    springs.gamma_n = prm.get_double("Normal damping");
    springs.gamma_t = prm.get_double("Tangential damping");
    settings.time_step               = prm.get_double("Time step");
    // A fixed step this short never ends a run (1e-301 s looped for ever):
    // one simulated microsecond would already take more than 1e4 steps.
    if (settings.time_step != 0 && settings.time_step < minimum_time_step)
      throw InputError("DEM/Time step = " + prm.get("Time step") +
                       " s: must be 0 (automatic) or in [1e-10, 1] s; a shorter fixed step makes "
                       "the number of steps absurd");
    settings.time_step_fraction      = prm.get_double("Time step fraction");
    settings.characteristic_velocity = prm.get_double("Characteristic velocity");
    settings.skin                    = prm.get_double("Skin");
    settings.threads                 = capped_threads(unsigned(prm.get_integer("Threads")));
    settings.prefetch                = prefetch_from_name(prm.get("Prefetch"));
    settings.rotation                = prm.get_bool("Rotation");
    settings.dimension               = prm.get_integer("Dimension");
    settings.disks                   = prm.get("Two-dimensional particles") == "disks";
    settings.disk_thickness          = prm.get_double("Disk thickness");
    const auto g = dealii::Utilities::string_to_double(
      dealii::Utilities::split_string_list(prm.get("Gravity")));
    settings.gravity              = Vector3(g[0], g[1], g[2]);
    settings.lees_edwards       = prm.get_bool("Lees-Edwards");
    settings.shear_rate         = prm.get_double("Shear rate");
    settings.shear_direction    = int(prm.get("Shear direction")[0] - 'x');
    settings.gradient_direction = int(prm.get("Gradient direction")[0] - 'x');
    if (settings.lees_edwards && settings.shear_direction == settings.gradient_direction)
      throw InputError("DEM/Gradient direction: must differ from the Shear direction (both are " +
                       prm.get("Shear direction") + ")");
    settings.max_overlap_fraction = prm.get_double("Maximum overlap fraction");
    settings.max_speed            = prm.get_double("Maximum speed");
    const int n_species           = prm.get_integer("Number of species");
    species.clear();
    sizes.clear();
    for (int s = 1; s <= n_species; ++s)
      {
        prm.enter_subsection("Species " + std::to_string(s));
        species.push_back({prm.get_double("Density"), prm.get_double("Young's modulus"),
                           prm.get_double("Poisson's ratio"), prm.get_double("Restitution"),
                           prm.get_double("Friction")});
        sizes.push_back({prm.get_double("Diameter"), prm.get_double("Polydispersity")});
        prm.leave_subsection();
      }
    prm.leave_subsection();
    if ((model.normal == "hooke" && springs.k_n <= 0) || (model.normal == "hertz" && springs.K_n <= 0))
      throw InputError("DEM/Normal stiffness (or Hertz normal stiffness): must be > 0 for the '" +
                       model.normal + "' normal model");
  }
  namespace
  {
    std::string number(double x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }
  } // namespace

  void declare_chute_geometry(dealii::ParameterHandler &prm, const ChuteGeometry &c)
  {
    prm.declare_entry("Length", number(c.length), Double(2.7, 200),
                      "[d] Periodic length L_x along the flow, in diameters of species 0 (thesis "
                      "ch. 2 and Silbert et al. 2001: 20).");
    prm.declare_entry("Width", number(c.width), Double(2.7, 200), "[d] Periodic width L_y, in diameters.");
    prm.declare_entry("Depth", number(c.depth), Double(2, 500),
                      "[d] Nominal flow depth: the number of spheres is Initial solid fraction x "
                      "L_x L_y Depth / (pi d^3/6) (thesis: 40; the measured depth is reported).");
    prm.declare_entry("Inclination", number(c.inclination), Double(0, 60),
                      "[deg] Slope angle theta; gravity is |DEM/Gravity| (sin theta, 0, -cos theta). "
                      "Silbert et al. (2001) find steady flow for about 20-26 deg.");
    prm.declare_entry("Base", c.base == RoughBase::Kind::random ? "random" : "lattice",
                      Selection("lattice|random"),
                      "[-] The rough base of glued spheres. lattice: a touching square lattice "
                      "(ordered; thesis ch. 2). random: random sequential addition of spheres "
                      "whose projected disks do not overlap, up to Base coverage (disordered, "
                      "as in Silbert et al. 2001). Monodisperse flows over an ordered base can "
                      "order into sliding layers and never settle; the summary's layering "
                      "order shows it.");
    prm.declare_entry("Base particle diameter", number(c.base_diameter), Double(0.5, 5),
                      "[d] Diameter d_w of the glued spheres of the rough base (thesis ch. 2: "
                      "d_w = 2 d on the lattice).");
    prm.declare_entry("Base roughness", number(c.base_roughness), Double(0, 0.5),
                      "[d_w] Random heights of the base spheres: centres uniform in [d_w/2, "
                      "d_w/2 (1 + 2 roughness)] above the floor.");
    prm.declare_entry("Base coverage", number(c.base_coverage), Double(0.05, 0.5),
                      "[-] Base = random: projected area fraction N pi d_w^2/4 / (L_x L_y) of "
                      "the base spheres (random sequential addition jams at 0.547). Not used "
                      "by the lattice.");
    prm.declare_entry("Initial solid fraction", number(c.initial_solid_fraction), Double(0.3, 0.64),
                      "[-] Solid fraction used only to turn Depth into a number of spheres.");
  }

  ChuteGeometry parse_chute_geometry(dealii::ParameterHandler &prm, const std::string &section)
  {
    ChuteGeometry c;
    c.length                 = prm.get_double("Length");
    c.width                  = prm.get_double("Width");
    c.depth                  = prm.get_double("Depth");
    c.inclination            = prm.get_double("Inclination");
    c.base                   = RoughBase::parse_kind(prm.get("Base"), section + "/Base");
    c.base_diameter          = prm.get_double("Base particle diameter");
    c.base_roughness         = prm.get_double("Base roughness");
    c.base_coverage          = prm.get_double("Base coverage");
    c.initial_solid_fraction = prm.get_double("Initial solid fraction");
    return c;
  }
} // namespace granular::dem
