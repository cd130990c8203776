// Scene `dem_shear_cell`: pressure-controlled plane shear of frictional
// spheres between two rough walls of glued particles (DEM), periodic in x and
// y. The bottom wall is fixed; the top wall moves at V along x and is
// servo-controlled along z (dem/servo.h) so that the normal force on it
// matches P A. One run per target inertial number, from the largest I down
// (each starts from the previous steady state), each until
// calibration::analyse_shear_cell_series finds μ, φ and P steady; the bulk
// (away from the walls) is coarse grained at every output step. Then the
// μ(I) and φ(I) fits, calibration.prm and the plots
// (docs/theory/calibration.md §10).
#include <granular/calibration/calibration.h>
#include <granular/calibration/report.h>
#include <granular/calibration/shear_cell_bulk.h>
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/dem/parameters.h>
#include <granular/dem/servo.h>
#include <granular/dem/shear_cell.h>
#include <granular/dem/system.h>
#include <granular/io/csv.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <random>
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;
    using dem::Vector3;


    struct ShearCellParameters
    {
      double              pressure = 5000;     // Pa
      double              length_x = 6, length_y = 6, height = 18; // in d
      std::vector<double> inertial_numbers;
      double              strain_per_output = 0.02, minimum_strain = 2, maximum_strain = 30;
      double              check_interval = 0.5;
      double              wall_margin = 3.0;   // in d
      double              cg_width = 0.5;      // in d
      double              damping_ratio = 1.0, wall_mass_factor = 1.0;
      double              wall_roughness = 0.2; // in d
      double              ramp_strain = 0.1;
      double              pressure_tolerance = 0.05;
      unsigned            seed = 1;
      double reference_shear_rate = 0, reference_pressure = 0; // 0: no reference state
    };

    const std::vector<std::string> series_columns{"time_s", "strain", "tau_Pa", "P_Pa", "phi",
                                                  "shear_rate_per_s", "wall_gap_m", "wall_normal_stress_Pa"};

    /// The phases of run(), in order: setup, compact, run_rate for each
    /// inertial number, calibrate; write_interrupted on a signal.
    class DemShearCellScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      /// One rate's run to steady state.
      struct RateRun
      {
        double                      I_target = 0, gamma = 0; ///< [-], [1/s]
        std::size_t                 steps_per_output = 1;
        double                      t0 = 0;                  ///< [s] start time
        calibration::ShearCellSeries series;
        calibration::SeriesAnalysis  analysis;
        std::vector<double>          wall_stress;            ///< [Pa] per output
        double                       V = 0;                  ///< [m/s] the imposed wall speed
      };

      void setup(RunContext &ctx);
      void compact(RunContext &ctx);
      void run_rate(RunContext &ctx, std::size_t r);
      /// One output interval of `run`; returns the strain reached.
      double advance(RateRun &run, Progress &progress);
      /// The series analysis with the servo's check.
      bool   is_steady(RateRun &run) const;
      void   record_rate(RunContext &ctx, const RateRun &run, double seconds);
      void   calibrate(RunContext &ctx);
      void   write_interrupted(RunContext &ctx);
      /// The grains and contact law, for calibration.prm.
      std::string describe_grains() const;

      ShearCellParameters       c;
      dem::DemParameters dem_prm; // the grains, contact law and integration (subsection DEM)

      // setup()
      double                        d = 0, rho_p = 0, A = 0, dt = 0;
      double                        k_contact = 0; ///< [N/m] of a typical contact
      std::optional<dem::ShearCell> cell;
      std::optional<dem::LoadServo> servo;
      std::chrono::steady_clock::time_point t_start;

      // run_rate(): the rates done and the one being run (what the
      // interrupted summary reports)
      std::vector<calibration::SteadyShearSample> samples;
      double      V_previous = 0; ///< [m/s] wall speed at the end of the previous rate
      io::Json    rates = io::Json::array();
      io::Table   table{series_columns};
      std::size_t current_rate = 0;
      std::string phase        = "compaction";
    };

    // The entries of the scene's own material subsection before it read the
    // shared `subsection DEM`: still declared, so that a file that sets one
    // is told where it went (exit 2) instead of running with other grains.
    struct RemovedEntry
    {
      const char *section, *name, *replacement;
    };
    const RemovedEntry removed_entries[] = {
      {"Material", "Density", "DEM/Species 1/Density"},
      {"Material", "Diameter", "DEM/Species 1/Diameter"},
      {"Material", "Polydispersity", "DEM/Species 1/Polydispersity (default 0; this entry's was 0.1)"},
      {"Material", "Contact law",
       "DEM/Normal model, Damping model, Tangential model, Friction model (lsd: hooke, restitution, "
       "linear_history, coulomb; hertz: hertz/material, hertz/liggghts, mindlin, coulomb, the defaults)"},
      {"Material", "Young's modulus", "DEM/Species 1/Young's modulus (default 5e7 Pa; this entry's was 5e6)"},
      {"Material", "Poisson's ratio", "DEM/Species 1/Poisson's ratio (default 0.3; this entry's was 0.2)"},
      {"Material", "Characteristic velocity", "DEM/Characteristic velocity"},
      {"Material", "Normal stiffness", "DEM/Normal stiffness"},
      {"Material", "Tangential stiffness ratio", "DEM/Tangential stiffness, in N/m (= ratio x k_n)"},
      {"Material", "Restitution", "DEM/Species 1/Restitution"},
      {"Material", "Friction", "DEM/Species 1/Friction"},
      {"Material", "Time step fraction", "DEM/Time step fraction (default 0.02; this entry's was 0.05)"},
      {"Shear cell", "Threads", "DEM/Threads"},
    };

    void DemShearCellScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection("Shear cell");
      prm.declare_entry("Pressure", "5000", Patterns::Double(1e-3, 1e9),
                        "[Pa] Imposed normal stress P on the top wall (servo target P A). With the "
                        "default k_n and d the stiffness number k_n/(P d) is 2564.");
      prm.declare_entry("Length", "6", Patterns::Double(2.7, 100),
                        "[d] Periodic length L_x along the flow, in mean diameters (>= 2.7: the "
                        "minimum-image bound of the neighbour search).");
      prm.declare_entry("Width", "6", Patterns::Double(2.7, 100),
                        "[d] Periodic width L_y, in mean diameters.");
      prm.declare_entry("Height", "18", Patterns::Double(4, 200),
                        "[d] Initial height of the loose packing between the walls, in mean "
                        "diameters (it compacts to about 0.6 of it under P).");
      prm.declare_entry("Inertial numbers", "0.6, 0.3, 0.15, 0.07, 0.03, 0.01, 0.003",
                        Patterns::List(Patterns::Double(1e-5, 1), 4, 50),
                        "[-] Target inertial numbers I of the sweep, gamma_dot = I sqrt(P/rho_p)/d; "
                        "at least 4 distinct values (the mu(I) fit has 3 parameters). Run from "
                        "the largest down; the measured I is what the fit uses.");
      prm.declare_entry("Strain per output", "0.02", Patterns::Double(1e-4, 1),
                        "[-] Shear strain gamma_dot t between two coarse-grained output steps.");
      prm.declare_entry("Minimum strain", "2", Patterns::Double(0, 1e4),
                        "[-] Strain run at each shear rate before steady state is tested.");
      prm.declare_entry("Maximum strain", "30", Patterns::Double(0.1, 1e5),
                        "[-] Time limit per shear rate, as a strain: not steady by then is a "
                        "numerical failure (exit 3) with the diagnostics.");
      prm.declare_entry("Check interval", "0.5", Patterns::Double(1e-3, 1e4),
                        "[-] Strain between two steady-state tests.");
      prm.declare_entry("Wall margin", "3", Patterns::Double(0.5, 50),
                        "[d] Distance from the wall-particle centres excluded from the coarse-"
                        "grained bulk, in mean diameters.");
      prm.declare_entry("CG width", "0.5", Patterns::Double(0.05, 10),
                        "[d] Standard deviation w of the Gaussian kernel of the z-profile, in "
                        "mean diameters (bulk averages of stress and phi do not depend on it; "
                        "the velocity slope and kinetic stress are taken relative to u(z)).");
      prm.declare_entry("Servo damping ratio", "1", Patterns::Double(0, 100),
                        "[-] zeta in c = 2 zeta sqrt(K M) of the top-wall servo, K = k_n A/(d H) "
                        "the column stiffness estimate (docs/theory/calibration.md).");
      prm.declare_entry("Wall mass factor", "1", Patterns::Double(1e-3, 1e3),
                        "[-] Servo mass M in units of the total mass of the top wall's glued "
                        "particles.");
      prm.declare_entry("Wall roughness", "0.2", Patterns::Double(0, 0.5),
                        "[d] Random vertical offset (uniform +-) of the glued wall particles.");
      prm.declare_entry("Ramp strain", "0.1", Patterns::Double(1e-3, 10),
                        "[-] Strain over which the wall speed ramps linearly from the previous "
                        "rate's to the new one (an impulsive start crushes the first layer; soft "
                        "Hertz particles need a longer ramp than the glass-bead default).");
      prm.declare_entry("Pressure tolerance", "0.05", Patterns::Double(1e-4, 1),
                        "[-] A steady window is accepted only if the mean normal stress on the top "
                        "wall over it is within this fraction of Pressure plus 3 standard errors "
                        "(batch means): the servo has caught up with the dilatancy of the new rate.");
      prm.declare_entry("Reference shear rate", "0", Patterns::Double(0, 1e9),
                        "[1/s] gamma_dot of the reference state at which eta = tau/gamma_dot and "
                        "the Bingham equivalent are written to calibration.prm and summary.json "
                        "(0: none). Needs Reference pressure > 0 too.");
      prm.declare_entry("Reference pressure", "0", Patterns::Double(0, 1e12),
                        "[Pa] P of the reference state (0: none); tau_y = mu_s P is reported there.");
      prm.declare_entry("Seed", "1", Patterns::Integer(0, 1 << 30), "[-] Random seed.");
      prm.leave_subsection();
      for (const RemovedEntry &e : removed_entries)
        {
          prm.enter_subsection(e.section);
          prm.declare_entry(e.name, "", Patterns::Anything(),
                            std::string("[removed] The grains come from subsection DEM: use ") + e.replacement +
                              ". Setting this entry is an error.");
          prm.leave_subsection();
        }
      dem::DemParameters::declare_parameters(prm);
    }

    void DemShearCellScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Shear cell");
      c.pressure          = prm.get_double("Pressure");
      c.length_x          = prm.get_double("Length");
      c.length_y          = prm.get_double("Width");
      c.height            = prm.get_double("Height");
      c.inertial_numbers  = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get("Inertial numbers")));
      c.strain_per_output = prm.get_double("Strain per output");
      c.minimum_strain    = prm.get_double("Minimum strain");
      c.maximum_strain    = prm.get_double("Maximum strain");
      c.check_interval    = prm.get_double("Check interval");
      c.wall_margin       = prm.get_double("Wall margin");
      c.cg_width          = prm.get_double("CG width");
      c.damping_ratio     = prm.get_double("Servo damping ratio");
      c.wall_mass_factor  = prm.get_double("Wall mass factor");
      c.wall_roughness    = prm.get_double("Wall roughness");
      c.pressure_tolerance = prm.get_double("Pressure tolerance");
      c.ramp_strain        = prm.get_double("Ramp strain");
      c.reference_shear_rate = prm.get_double("Reference shear rate");
      c.reference_pressure   = prm.get_double("Reference pressure");
      c.seed              = unsigned(prm.get_integer("Seed"));
      prm.leave_subsection();
      std::string moved;
      for (const RemovedEntry &e : removed_entries)
        {
          prm.enter_subsection(e.section);
          if (!prm.get(e.name).empty())
            moved += std::string("\n  ") + e.section + "/" + e.name + " -> " + e.replacement;
          prm.leave_subsection();
        }
      if (!moved.empty())
        throw InputError("dem_shear_cell reads its grains, contact law and time step from subsection DEM "
                         "(dem::DemParameters, as dem_chute does); move these entries (defaults differ, "
                         "docs/parameters/dem_shear_cell.md):" + moved);
      dem_prm.parse_parameters(prm);
      const dem::DemSystemOptions &set = dem_prm.settings;
      if (dem_prm.species.size() != 1)
        throw InputError("DEM/Number of species: dem_shear_cell takes one species (the walls are made of it)");
      if (set.dimension != 3)
        throw InputError("DEM/Dimension: dem_shear_cell is a 3D scene (got " + std::to_string(set.dimension) + ")");
      if (set.lees_edwards)
        throw InputError("DEM/Lees-Edwards: dem_shear_cell shears between rough walls; set it false");
      if (set.gravity.norm() != 0.0)
        throw InputError("DEM/Gravity: the shear cell runs without gravity (the calibration needs a uniform "
                         "pressure); set DEM/Gravity = 0, 0, 0");
      const dem::ContactModelKeywords &m = dem_prm.model;
      if (m.normal != "hooke" && m.normal != "hertz" && m.normal != "hertz/material")
        throw InputError("DEM/Normal model = " + m.normal + ": dem_shear_cell needs hooke, hertz or hertz/material "
                         "(the servo's stiffness estimate)");

      std::vector<double> sorted = c.inertial_numbers;
      std::sort(sorted.begin(), sorted.end(), std::greater<double>());
      sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
      if (sorted.size() < 4)
        throw InputError("Shear cell/Inertial numbers: need at least 4 distinct values (the "
                         "mu(I) fit has 3 parameters), got " + std::to_string(sorted.size()));
      c.inertial_numbers = sorted;
      if (!(c.maximum_strain > c.minimum_strain))
        throw InputError("Shear cell/Maximum strain (" + std::to_string(c.maximum_strain) +
                         ") must exceed Minimum strain (" + std::to_string(c.minimum_strain) + ")");
      if (c.maximum_strain / c.strain_per_output < 40)
        throw InputError("Shear cell/Maximum strain: must allow at least 40 output steps "
                         "(Strain per output = " + std::to_string(c.strain_per_output) +
                         "): the steady-state test needs 2 x 20 batches");
      if ((c.reference_shear_rate > 0.0) != (c.reference_pressure > 0.0))
        throw InputError("Shear cell/Reference shear rate and Reference pressure: give both (> 0) "
                         "or neither (0), got " + std::to_string(c.reference_shear_rate) + " 1/s and " +
                         std::to_string(c.reference_pressure) + " Pa");
      if (2.0 * c.wall_margin + 1.0 > 0.55 * c.height)
        throw InputError("Shear cell/Wall margin: 2 x margin + 1 d must leave a bulk inside the "
                         "compacted height (about 0.6 x Height = " +
                         std::to_string(0.6 * c.height) + " d)");
    }

    std::string fmt(double x, int precision = 4)
    {
      std::ostringstream s;
      s << std::setprecision(precision) << x;
      return s.str();
    }

    void DemShearCellScene::run(RunContext &ctx)
    {
      setup(ctx);
      // SIGINT/SIGTERM (core/interrupt.h): the series of the rate being run,
      // the rates done, and the DEM state with the servo's velocity and the
      // rate index (DemSystem::load_checkpoint reads it) go out before the
      // driver marks the summary "interrupted".
      try
        {
          compact(ctx);
          for (std::size_t r = 0; r < c.inertial_numbers.size(); ++r)
            run_rate(ctx, r);
        }
      catch (const Interrupted &)
        {
          write_interrupted(ctx);
          throw;
        }
      calibrate(ctx);
    }

    /// The cell (dem/shear_cell.h): glued bottom layer at z ~ 0, loose
    /// lattice, glued top layer; the servo that holds the top wall at P A.
    void DemShearCellScene::setup(RunContext &ctx)
    {
      const dem::Material &material = dem_prm.species[0];
      d     = dem_prm.sizes[0].diameter;
      rho_p = material.density;
      A     = c.length_x * d * (c.length_y * d);
      std::mt19937_64 rng(c.seed);
      // Hertz: the tangent stiffness at the overlap that carries F = P d².
      k_contact = dem::typical_contact_stiffness(dem_prm.model, material, dem_prm.springs, d, c.pressure * d * d);
      cell.emplace(dem::build_shear_cell({c.length_x, c.length_y, c.height, c.wall_roughness}, dem_prm.species,
                                         dem_prm.sizes[0], dem_prm.springs, dem_prm.model, dem_prm.settings,
                                         std::sqrt(c.pressure / rho_p), rng));
      const double M = c.wall_mass_factor * cell->top_mass;
      const double K = k_contact * A / (d * c.height * d);
      servo.emplace(dem::ServoOptions{c.pressure * A, M, dem::servo_damping(K, M, c.damping_ratio)});
      dt = cell->system.time_step();
      ctx.log() << "dem_shear_cell: " << cell->n_mobile << " mobile spheres, 2 x " << cell->n_wall
                << " glued wall spheres, " << (dem_prm.model.normal == "hooke" ? "lsd" : "hertz")
                << ", dt = " << dt << " s, k_n/(P d) = " << k_contact / (c.pressure * d) << "\n";
      t_start = std::chrono::steady_clock::now();
    }

    std::string DemShearCellScene::describe_grains() const
    {
      const dem::Material            &material = dem_prm.species[0];
      const dem::SpringCoefficients  &springs  = dem_prm.springs;
      const dem::ContactModelKeywords &law     = dem_prm.model;
      std::ostringstream source;
      const std::string  keywords = law.normal + "/" + law.damping + "/" + law.tangential + "/" + law.friction;
      if (law.normal == "hooke")
        source << "dem_shear_cell: LSD (" << keywords << "), e = " << material.restitution
               << ", mu_p = " << material.friction << ", k_n = " << springs.k_n
               << " N/m, k_t/k_n = " << fmt(springs.k_t / springs.k_n) << ", d = ";
      else if (law.normal == "hertz/material")
        source << "dem_shear_cell: " << (law.tangential == "mindlin" ? "Hertz-Mindlin" : "Hertz") << " ("
               << keywords << "), E = " << material.youngs_modulus << " Pa, nu = " << material.poisson_ratio
               << ", e = " << material.restitution << ", mu_p = " << material.friction << ", d = ";
      else
        source << "dem_shear_cell: Hertz (" << keywords << "), K_n = " << springs.K_n
               << " N/m^1.5, e = " << material.restitution << ", mu_p = " << material.friction << ", d = ";
      source << d << " m +- " << dem_prm.sizes[0].polydispersity << " d, rho_p = " << rho_p
             << " kg/m^3, P = " << c.pressure << " Pa, cell " << c.length_x << " x " << c.length_y
             << " d, " << cell->n_mobile << " spheres between rough walls, Gaussian CG z-profile w = "
             << c.cg_width << " d over the bulk " << c.wall_margin << " d from the walls";
      return source.str();
    }

    /// Compaction without shear: the servo presses the loose lattice down
    /// until the wall force matches P A and the gap stops changing.
    void DemShearCellScene::compact(RunContext &ctx)
    {
      dem::DemSystem   &sys        = cell->system;
      const double      t_p        = d * std::sqrt(rho_p / c.pressure); // inertial time
      const std::size_t n_chunk    = std::max<std::size_t>(1, std::size_t(std::round(t_p / dt)));
      const std::size_t max_chunks = 20000;
      Progress          progress("dem_shear_cell compaction", 1.0, ctx.is_root());
      double            gap_old = cell->gap();
      std::size_t       chunk = 0, quiet = 0;
      for (; chunk < max_chunks && quiet < 5; ++chunk)
        {
          const double f_mean = dem::advance_with_servo(*cell, *servo, n_chunk, [](double) { return 0.0; });
          const double gap = cell->gap();
          const bool   settled =
            std::abs(gap - gap_old) < 1e-3 * d && std::abs(f_mean / (c.pressure * A) - 1.0) < 0.05;
          quiet   = settled ? quiet + 1 : 0;
          gap_old = gap;
          progress.update(0.0, "t = " + fmt(sys.time()) + " s, gap " + fmt(gap / d) + " d, wall force / PA " +
                                 fmt(f_mean / (c.pressure * A)));
        }
      if (quiet < 5)
        throw NumericalFailure("dem_shear_cell: the packing did not settle under P within " +
                               fmt(double(max_chunks) * t_p) + " s (gap " + fmt(gap_old / d) + " d)");
      progress.finish("gap " + fmt(gap_old / d) + " d after " + fmt(sys.time()) + " s");
    }

    /// Rate r, started from the previous rate's steady state, until the
    /// series analysis and the servo agree it is steady.
    void DemShearCellScene::run_rate(RunContext &ctx, std::size_t r)
    {
      RateRun run;
      run.I_target = c.inertial_numbers[r];
      run.gamma    = run.I_target * (std::sqrt(c.pressure / rho_p) / d);
      const double steps_per_output_d = c.strain_per_output / (run.gamma * dt);
      run.steps_per_output = std::max<std::size_t>(1, std::size_t(std::round(steps_per_output_d)));
      const auto rate_start = std::chrono::steady_clock::now();
      run.t0           = cell->system.time();
      run.series.label = "I = " + fmt(run.I_target, 3);
      table            = io::Table(series_columns);
      current_rate     = r;
      phase            = "rate " + std::to_string(r) + " (" + run.series.label + ")";
      Progress   progress("dem_shear_cell " + run.series.label, c.maximum_strain, ctx.is_root());
      const bool steady = calibration::run_until_steady([&] { return advance(run, progress); },
                                                        [&] { return is_steady(run); },
                                                        {c.minimum_strain, c.check_interval, c.maximum_strain});
      const std::string series_file = "shear_cell_series_" + std::to_string(r) + ".csv";
      if (!steady)
        {
          if (ctx.is_root())
            table.write_csv(ctx.path(series_file));
          throw NumericalFailure("dem_shear_cell " + run.series.label + ": no steady state within the time limit "
                                 "(Maximum strain = " + fmt(c.maximum_strain) + ", t = " +
                                 fmt(cell->system.time() - run.t0) + " s). Diagnostics:\n" +
                                 run.analysis.diagnostics);
        }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - rate_start).count();
      progress.finish("steady after strain " + fmt(run.gamma * (cell->system.time() - run.t0)));
      if (ctx.is_root())
        table.write_csv(ctx.path(series_file));
      record_rate(ctx, run, seconds);
    }

    double DemShearCellScene::advance(RateRun &run, Progress &progress)
    {
      dem::DemSystem &sys   = cell->system;
      const double    gamma = run.gamma;
      // Wall velocity: the imposed γ̇ times the current wall gap, reached by a
      // linear ramp from the previous rate's over Ramp strain (default 0.1; an
      // impulsive start at I ~ 1 crushes the first layer: overlap explosion).
      run.V         = gamma * cell->gap();
      const double f_wall = // mean wall force over the output interval
        dem::advance_with_servo(*cell, *servo, run.steps_per_output, [&](const double t) {
          const double ramp = std::min(1.0, gamma * (t - run.t0) / c.ramp_strain);
          return V_previous + ramp * (run.V - V_previous);
        });
      run.wall_stress.push_back(f_wall / A);
      const double z_t = cell->top_height(), z_bottom = cell->z_bottom;
      const calibration::BulkState b =
        calibration::coarse_grain_bulk(sys, z_bottom + c.wall_margin * d, z_t - c.wall_margin * d, c.cg_width * d);
      const double t      = sys.time() - run.t0;
      const double strain = gamma * t;
      if (!(b.pressure > 0.0) || !std::isfinite(b.tau))
        throw NumericalFailure("dem_shear_cell " + run.series.label + ": bulk pressure " + std::to_string(b.pressure) +
                               " Pa at strain " + std::to_string(strain) + " (the packing lost contact)");
      calibration::ShearCellSeries &series = run.series;
      series.time.push_back(t);
      series.shear_stress.push_back(b.tau);
      series.pressure.push_back(b.pressure);
      series.solid_fraction.push_back(b.phi);
      series.shear_rate.push_back(std::max(0.0, b.shear_rate));
      table.add_row({t, strain, b.tau, b.pressure, b.phi, b.shear_rate, z_t - z_bottom, run.wall_stress.back()});
      progress.update(strain, "step " + std::to_string(sys.step_count()) + ", gap " + fmt((z_t - z_bottom) / d) +
                                " d, phi " + fmt(b.phi) + ", mu " + fmt(b.tau / b.pressure));
      return strain;
    }

    bool DemShearCellScene::is_steady(RateRun &run) const
    {
      run.analysis = calibration::analyse_shear_cell_series(run.series, calibration::GrainProperties{d, rho_p});
      if (!run.analysis.steady)
        return false;
      // The servo must have caught up: the mean wall stress over the window
      // equals P within the tolerance plus 3 batch-means SEs (collisional
      // flows at large I have a very noisy wall force).
      const calibration::BatchMeans wall =
        calibration::batch_means(run.wall_stress, run.analysis.start_index, run.wall_stress.size(), 20);
      const double mean = wall.mean, se = wall.standard_error;
      if (std::abs(mean - c.pressure) <= c.pressure_tolerance * c.pressure + 3.0 * se)
        return true;
      run.analysis.steady = false;
      run.analysis.diagnostics += "wall normal stress: mean " + fmt(mean) + " +- " + fmt(se, 2) +
                                  " Pa over the window, not within " + fmt(c.pressure_tolerance) +
                                  " P + 3 SE of P = " + fmt(c.pressure) + " Pa (servo still moving)\n";
      return false;
    }

    void DemShearCellScene::record_rate(RunContext &ctx, const RateRun &run, double seconds)
    {
      calibration::SteadyShearSample s = run.analysis.sample;
      s.label                          = run.series.label;
      samples.push_back(s);
      V_previous            = run.V;
      const double strain   = run.gamma * (cell->system.time() - run.t0);
      ctx.log() << "  " << run.series.label << ": I = " << fmt(s.inertial_number.value) << ", mu = "
                << fmt(s.friction.value) << " +- " << fmt(s.friction.standard_error, 2)
                << ", phi = " << fmt(s.solid_fraction.value) << ", P = " << fmt(s.pressure.value)
                << " Pa, strain " << fmt(strain) << " in " << format_duration(seconds) << "\n";
      io::Json row = io::Json::object();
      row["target_inertial_number"]   = run.I_target;
      row["inertial_number"]          = s.inertial_number.value;
      row["friction"]                 = s.friction.value;
      row["friction_standard_error"]  = s.friction.standard_error;
      row["solid_fraction"]           = s.solid_fraction.value;
      row["pressure_Pa"]              = s.pressure.value;
      row["wall_speed_m_per_s"]       = run.V;
      row["strain_run"]               = strain;
      row["steps"]                    = double(cell->system.step_count());
      row["wall_time_s"]              = seconds;
      rates.push_back(row);
    }

    /// The μ(I) and φ(I) fits, calibration.prm and the plots.
    void DemShearCellScene::calibrate(RunContext &ctx)
    {
      const calibration::GrainProperties   grains{d, rho_p}; // mean diameter of d(1 ± p)
      const calibration::CalibrationResult result = calibration::calibrate(samples, grains, describe_grains());
      calibration::FragmentOptions          fo;
      if (c.reference_shear_rate > 0.0)
        fo.reference = calibration::ReferenceState{c.reference_shear_rate, c.reference_pressure};
      io::Json &summary = ctx.summary();
      const io::Json cal = calibration::calibration_summary(result, fo);
      for (const auto &[key, value] : cal.members())
        summary[key] = value;
      summary["rates"]            = rates;
      summary["n_mobile_spheres"] = double(cell->n_mobile);
      summary["time_step_s"]      = dt;
      summary["stiffness_number"] = k_contact / (c.pressure * d); // Hertz: tangent k at F = P d²
      summary["contact_law"]      = dem_prm.model.normal == "hooke" ? "lsd" : "hertz";
      summary["imposed_pressure_Pa"] = c.pressure;
      summary["dem_wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      if (ctx.is_root())
        calibration::write_calibration_outputs(ctx.output_dir(), result, fo);
      ctx.log() << "  mu_s = " << fmt(cal.at("mu_s").as_number()) << ", mu_2 = "
                << fmt(cal.at("mu_2").as_number()) << ", I_0 = " << fmt(cal.at("I_0").as_number())
                << ", phi_max = " << fmt(cal.at("phi_max").as_number()) << " (95 % CIs in summary.json)\n"
                << "  calibration.prm: " << ctx.path("calibration.prm").string() << "\n";
    }

    void DemShearCellScene::write_interrupted(RunContext &ctx)
    {
      io::Json &summary                 = ctx.summary();
      summary["interrupted_during"]     = phase;
      summary["rates"]                  = rates;
      summary["rates_done"]             = double(samples.size());
      summary["n_mobile_spheres"]       = double(cell->n_mobile);
      summary["time_step_s"]            = dt;
      summary["time_reached_s"]         = cell->system.time();
      summary["steps"]                  = double(cell->system.step_count());
      summary["state_checkpoint"]       = "dem-shear-cell-state.ckp";
      if (!ctx.is_root())
        return;
      if (table.n_rows() > 0)
        table.write_csv(ctx.path("shear_cell_series_" + std::to_string(current_rate) + ".csv"));
      cell->system.save_checkpoint(ctx.path("dem-shear-cell-state.ckp"),
                                   {{"rate_index", {double(current_rate)}},
                                    {"servo_velocity", {servo->velocity()}},
                                    {"previous_wall_speed", {V_previous}}});
      ctx.log() << "dem_shear_cell: stopped during " << phase << " at t = " << fmt(cell->system.time())
                << " s after " << samples.size() << " of " << c.inertial_numbers.size()
                << " rates; series and dem-shear-cell-state.ckp written\n";
    }
  } // namespace

  std::unique_ptr<Scene> make_dem_shear_cell_scene() { return std::make_unique<DemShearCellScene>(); }
} // namespace granular
