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
#include <granular/analysis/linear_fit.h>
#include <granular/calibration/calibration.h>
#include <granular/calibration/dem_snapshot.h>
#include <granular/calibration/report.h>
#include <granular/cg/coarse_grainer.h>
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/dem/bed.h>
#include <granular/dem/parameters.h>
#include <granular/dem/rough_base.h>
#include <granular/dem/servo.h>
#include <granular/dem/system.h>
#include <granular/io/csv.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;
    using dem::Vector3;

    struct CellSettings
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

    /// The bulk fields of one output step.
    struct BulkState
    {
      double tau = 0, pressure = 0, phi = 0, shear_rate = 0;
    };

    class DemShearCellScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      CellSettings       c;
      dem::DemParameters dem_prm; // the grains, contact law and integration (subsection DEM)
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
      const dem::DemSettings &set = dem_prm.settings;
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

    /// Bulk τ = -σ_xz (symmetric part), P = tr σ / 3, φ, γ̇ = slope of u_x(z)
    /// from a Gaussian z-profile over [z_lo, z_hi].
    BulkState coarse_grain_bulk(const dem::DemSystem &sys, double z_lo, double z_hi, double width)
    {
      const int n = std::max(4, int(std::ceil((z_hi - z_lo) / (0.5 * width))) + 1);
      cg::CoarseGrainingOptions o;
      o.kernel = cg::KernelType::gaussian;
      o.width  = width;
      const cg::CoarseGrainer grainer(o, cg::EvaluationSet::profile(2, z_lo, z_hi, n));
      const auto              fields = grainer.evaluate(calibration::dem_snapshot(sys));
      const auto             &z      = grainer.evaluation_set().points;
      BulkState               b;
      std::vector<double>     zs, us;
      for (std::size_t k = 0; k < fields.size(); ++k)
        {
          const Eigen::Matrix3d s = fields[k].stress();
          b.tau += -0.5 * (s(0, 2) + s(2, 0));
          b.pressure += fields[k].pressure(3);
          b.phi += fields[k].solid_fraction;
          zs.push_back(z[k].z());
          us.push_back(fields[k].velocity.x());
        }
      const double m = double(fields.size());
      b.tau /= m;
      b.pressure /= m;
      b.phi /= m;
      // A non-finite velocity is left to the caller's check of tau and P.
      b.shear_rate = std::all_of(us.begin(), us.end(), [](double u) { return std::isfinite(u); })
                       ? analysis::fit_line(zs, us).slope
                       : std::numeric_limits<double>::quiet_NaN();
      return b;
    }

    std::string fmt(double x, int precision = 4)
    {
      std::ostringstream s;
      s << std::setprecision(precision) << x;
      return s.str();
    }

    void DemShearCellScene::run(RunContext &ctx)
    {
      const dem::Material            &material = dem_prm.species[0];
      const dem::SpringCoefficients  &springs  = dem_prm.springs;
      const dem::ContactModelKeywords &law     = dem_prm.model;
      const double d = dem_prm.sizes[0].diameter, polydispersity = dem_prm.sizes[0].polydispersity;
      const double rho_p = material.density;
      const double Lx = c.length_x * d, Ly = c.length_y * d, A = Lx * Ly;
      const double d_max = d * (1.0 + polydispersity);
      std::mt19937_64 rng(c.seed);
      std::uniform_real_distribution<double> unit(-1.0, 1.0);

      // --- geometry: glued bottom layer at z ~ 0, loose lattice, glued top layer
      dem::Domain box;
      box.lo       = Vector3(0, 0, -2.0 * d);
      box.hi       = Vector3(Lx, Ly, 3.0 * c.height * d + 4.0 * d);
      box.periodic = {{true, true, false}};
      const bool        lsd         = law.normal == "hooke";
      const std::string contact_law = lsd ? "lsd" : "hertz";
      // Normal stiffness of a typical contact: k_n for LSD; for Hertz the tangent
      // stiffness dF/dδ at the overlap that carries F = P d²: 2 Y* sqrt(R* δ) with
      // Y* = E/(2(1 − ν²)) and R* = d/4 for two spheres of the mean size
      // (hertz/material), 3/2 K_n sqrt(δ) for the tabulated constant (hertz).
      double k_contact = springs.k_n;
      if (law.normal == "hertz/material")
        {
          const double Y = material.youngs_modulus / (2.0 * (1.0 - material.poisson_ratio * material.poisson_ratio));
          const double R = 0.25 * d, F = c.pressure * d * d;
          const double delta = std::pow(3.0 * F / (4.0 * Y * std::sqrt(R)), 2.0 / 3.0);
          k_contact = 2.0 * Y * std::sqrt(R * delta);
        }
      else if (law.normal == "hertz")
        k_contact = 1.5 * springs.K_n * std::sqrt(std::pow(c.pressure * d * d / springs.K_n, 2.0 / 3.0));
      dem::DemSystem sys(box, dem_prm.species, springs, law, dem_prm.settings);

      const int nwx = std::max(1, int(std::round(c.length_x))), nwy = std::max(1, int(std::round(c.length_y)));
      auto add_wall_layer = [&](double z0) {
        return dem::add_staggered_glued_layer(sys, box.lo, box.hi, nwx, nwy, z0, 0.5 * d,
                                              c.wall_roughness * d, 0, rng);
      };
      add_wall_layer(0.0);
      const int    nmx = std::max(1, int(std::floor(Lx / (1.05 * d_max))));
      const int    nmy = std::max(1, int(std::floor(Ly / (1.05 * d_max))));
      const double sz  = 1.05 * d_max;
      const int    nmz = std::max(2, int(std::round(c.height * d / sz)));
      const double z_first = (0.5 + c.wall_roughness) * d + 0.5 * d_max + 0.05 * d;
      dem::LooseLattice lattice; // dem/bed.h: nmx x nmy sites per layer, sz apart
      lattice.lo      = Vector3(0, 0, z_first);
      lattice.hi      = Vector3(Lx, Ly, 0);
      lattice.spacing = sz;
      for (const Vector3 &site : lattice.sites(std::size_t(nmx * nmy * nmz)))
        {
          const double  r = 0.5 * d * (1.0 + polydispersity * unit(rng));
          const Vector3 v = 0.01 * std::sqrt(c.pressure / rho_p) * Vector3(unit(rng), unit(rng), unit(rng));
          sys.add_particle(0, r, site, v);
        }
      const double z_top0 = z_first + (nmz - 1) * sz + 0.5 * d_max + (0.5 + c.wall_roughness) * d + 0.05 * d;
      const auto   top_members = add_wall_layer(z_top0);
      const std::size_t top      = sys.add_glued_group(top_members);
      const std::size_t n_mobile = std::size_t(nmx * nmy * nmz);

      auto wall_z = [&](std::size_t first, std::size_t count) {
        double z = 0;
        for (std::size_t k = 0; k < count; ++k)
          z += sys.particles().x[first + k].z();
        return z / double(count);
      };
      const std::size_t n_wall = std::size_t(nwx * nwy);
      const std::size_t first_top = top_members.front();
      const double      z_bottom  = wall_z(0, n_wall);

      double wall_mass = 0;
      for (const auto i : top_members)
        wall_mass += sys.particles().mass[i];
      const double M = c.wall_mass_factor * wall_mass;
      const double K = k_contact * A / (d * c.height * d);
      dem::LoadServo servo({c.pressure * A, M, dem::servo_damping(K, M, c.damping_ratio)});
      const double dt = sys.time_step();

      const calibration::GrainProperties grains{d, rho_p}; // mean diameter of d(1 ± p)
      const double shear_rate_unit = std::sqrt(c.pressure / rho_p) / d;
      std::ostringstream source;
      const std::string  keywords = law.normal + "/" + law.damping + "/" + law.tangential + "/" + law.friction;
      if (lsd)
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
      source << d << " m +- " << polydispersity << " d, rho_p = " << rho_p
             << " kg/m^3, P = " << c.pressure << " Pa, cell " << c.length_x << " x " << c.length_y
             << " d, " << n_mobile << " spheres between rough walls, Gaussian CG z-profile w = "
             << c.cg_width << " d over the bulk " << c.wall_margin << " d from the walls";

      ctx.log() << "dem_shear_cell: " << n_mobile << " mobile spheres, 2 x " << n_wall
                << " glued wall spheres, " << contact_law << ", dt = " << dt << " s, k_n/(P d) = "
                << k_contact / (c.pressure * d) << "\n";

      std::vector<calibration::SteadyShearSample> samples;
      double V_previous = 0; // wall speed at the end of the previous rate [m/s]
      io::Json rates = io::Json::array();
      const auto t_start = std::chrono::steady_clock::now();

      // SIGINT/SIGTERM (core/interrupt.h): the series of the rate being run,
      // the rates done, and the DEM state with the servo's velocity and the
      // rate index (DemSystem::load_checkpoint reads it) go out before the
      // driver marks the summary "interrupted".
      // The series of the rate being run lives out here: the handler runs
      // after the loop's locals are gone.
      const std::vector<std::string> series_columns{"time_s", "strain", "tau_Pa", "P_Pa", "phi",
                                                    "shear_rate_per_s", "wall_gap_m", "wall_normal_stress_Pa"};
      io::Table   table(series_columns);
      std::size_t current_rate = 0;
      std::string phase        = "compaction";
      auto             write_interrupted = [&] {
        io::Json &summary                 = ctx.summary();
        summary["interrupted_during"]     = phase;
        summary["rates"]                  = rates;
        summary["rates_done"]             = double(samples.size());
        summary["n_mobile_spheres"]       = double(n_mobile);
        summary["time_step_s"]            = dt;
        summary["time_reached_s"]         = sys.time();
        summary["steps"]                  = double(sys.step_count());
        summary["state_checkpoint"]       = "dem-shear-cell-state.ckp";
        if (!ctx.is_root())
          return;
        if (table.n_rows() > 0)
          table.write_csv(ctx.path("shear_cell_series_" + std::to_string(current_rate) + ".csv"));
        sys.save_checkpoint(ctx.path("dem-shear-cell-state.ckp"),
                            {{"rate_index", {double(current_rate)}},
                             {"servo_velocity", {servo.velocity()}},
                             {"previous_wall_speed", {V_previous}}});
        ctx.log() << "dem_shear_cell: stopped during " << phase << " at t = " << fmt(sys.time()) << " s after "
                  << samples.size() << " of " << c.inertial_numbers.size()
                  << " rates; series and dem-shear-cell-state.ckp written\n";
      };
      try
        {
          // --- compaction without shear: the servo presses the loose lattice down
          // until the wall force matches P A and the gap stops changing.
          {
            const double      t_p     = d * std::sqrt(rho_p / c.pressure); // inertial time
            const std::size_t n_chunk = std::max<std::size_t>(1, std::size_t(std::round(t_p / dt)));
            const std::size_t max_chunks = 20000;
            Progress progress("dem_shear_cell compaction", 1.0, ctx.is_root());
            double   gap_old = wall_z(first_top, n_wall) - z_bottom;
            std::size_t chunk = 0, quiet = 0;
            for (; chunk < max_chunks && quiet < 5; ++chunk)
              {
                double f_mean = 0;
                for (std::size_t s = 0; s < n_chunk; ++s)
                  {
                    sys.step();
                    const double f = sys.group_force(top).z();
                    f_mean += f / double(n_chunk);
                    sys.set_group_velocity(top, Vector3(0, 0, servo.update(f, dt)));
                  }
                const double gap = wall_z(first_top, n_wall) - z_bottom;
                const bool   settled =
                  std::abs(gap - gap_old) < 1e-3 * d && std::abs(f_mean / (c.pressure * A) - 1.0) < 0.05;
                quiet   = settled ? quiet + 1 : 0;
                gap_old = gap;
                progress.update(0.0, "t = " + fmt(sys.time()) + " s, gap " + fmt(gap / d) +
                                       " d, wall force / PA " + fmt(f_mean / (c.pressure * A)));
              }
            if (quiet < 5)
              throw NumericalFailure("dem_shear_cell: the packing did not settle under P within " +
                                     fmt(double(max_chunks) * t_p) + " s (gap " + fmt(gap_old / d) + " d)");
            progress.finish("gap " + fmt(gap_old / d) + " d after " + fmt(sys.time()) + " s");
          }

          for (std::size_t r = 0; r < c.inertial_numbers.size(); ++r)
            {
              const double I_target = c.inertial_numbers[r];
              const double gamma    = I_target * shear_rate_unit;
              const double steps_per_output_d = c.strain_per_output / (gamma * dt);
              const std::size_t steps_per_output = std::max<std::size_t>(1, std::size_t(std::round(steps_per_output_d)));
              const auto   rate_start = std::chrono::steady_clock::now();
              const double t0 = sys.time();
              calibration::ShearCellSeries series;
              series.label = "I = " + fmt(I_target, 3);
              table        = io::Table(series_columns);
              current_rate = r;
              phase         = "rate " + std::to_string(r) + " (" + series.label + ")";
              Progress progress("dem_shear_cell " + series.label, c.maximum_strain, ctx.is_root());
              calibration::SeriesAnalysis analysis;
              std::vector<double>         wall_stress;
              double V = 0;
              const bool steady = calibration::run_until_steady(
                [&] {
                  // Wall velocity: the imposed γ̇ times the current wall gap, reached by a
                  // linear ramp from the previous rate's over Ramp strain (default 0.1; an impulsive
                  // start at I ~ 1 crushes the first layer: overlap explosion).
                  const double gap = wall_z(first_top, n_wall) - z_bottom;
                  V = gamma * gap;
                  double f_wall = 0; // mean wall force over the output interval
                  for (std::size_t s = 0; s < steps_per_output; ++s)
                    {
                      sys.step();
                      const double f    = sys.group_force(top).z();
                      const double ramp = std::min(1.0, gamma * (sys.time() - t0) / c.ramp_strain);
                      f_wall += f / double(steps_per_output);
                      sys.set_group_velocity(top, Vector3(V_previous + ramp * (V - V_previous), 0,
                                                          servo.update(f, dt)));
                    }
                  wall_stress.push_back(f_wall / A);
                  const double z_t = wall_z(first_top, n_wall);
                  const BulkState b = coarse_grain_bulk(sys, z_bottom + c.wall_margin * d,
                                                        z_t - c.wall_margin * d, c.cg_width * d);
                  const double t      = sys.time() - t0;
                  const double strain = gamma * t;
                  if (!(b.pressure > 0.0) || !std::isfinite(b.tau))
                    throw NumericalFailure("dem_shear_cell " + series.label + ": bulk pressure " +
                                           std::to_string(b.pressure) + " Pa at strain " +
                                           std::to_string(strain) + " (the packing lost contact)");
                  series.time.push_back(t);
                  series.shear_stress.push_back(b.tau);
                  series.pressure.push_back(b.pressure);
                  series.solid_fraction.push_back(b.phi);
                  series.shear_rate.push_back(std::max(0.0, b.shear_rate));
                  table.add_row({t, strain, b.tau, b.pressure, b.phi, b.shear_rate, z_t - z_bottom,
                                 wall_stress.back()});
                  progress.update(strain, "step " + std::to_string(sys.step_count()) + ", gap " +
                                            fmt((z_t - z_bottom) / d) + " d, phi " + fmt(b.phi) +
                                            ", mu " + fmt(b.tau / b.pressure));
                  return strain;
                },
                [&] {
                  analysis = calibration::analyse_shear_cell_series(series, grains);
                  if (analysis.steady)
                    {
                      // The servo must have caught up: the mean wall stress over the
                      // window equals P within the tolerance plus 3 batch-means SEs
                      // (collisional flows at large I have a very noisy wall force).
                      const calibration::BatchMeans wall = calibration::batch_means(
                        wall_stress, analysis.start_index, wall_stress.size(), 20);
                      const double mean = wall.mean, se = wall.standard_error;
                      if (std::abs(mean - c.pressure) <= c.pressure_tolerance * c.pressure + 3.0 * se)
                        return true;
                      analysis.steady = false;
                      analysis.diagnostics += "wall normal stress: mean " + fmt(mean) + " +- " +
                                              fmt(se, 2) + " Pa over the window, not within " +
                                              fmt(c.pressure_tolerance) + " P + 3 SE of P = " +
                                              fmt(c.pressure) + " Pa (servo still moving)\n";
                    }
                  return false;
                },
                {c.minimum_strain, c.check_interval, c.maximum_strain});
              if (!steady)
                {
                  if (ctx.is_root())
                    table.write_csv(ctx.path("shear_cell_series_" + std::to_string(r) + ".csv"));
                  throw NumericalFailure(
                    "dem_shear_cell " + series.label + ": no steady state within the time limit "
                    "(Maximum strain = " + fmt(c.maximum_strain) + ", t = " + fmt(sys.time() - t0) +
                    " s). Diagnostics:\n" + analysis.diagnostics);
                }
              const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - rate_start).count();
              progress.finish("steady after strain " + fmt(gamma * (sys.time() - t0)));
              if (ctx.is_root())
                table.write_csv(ctx.path("shear_cell_series_" + std::to_string(r) + ".csv"));
              analysis.sample.label = series.label;
              samples.push_back(analysis.sample);
              V_previous = V;
              const auto &s = analysis.sample;
              ctx.log() << "  " << series.label << ": I = " << fmt(s.inertial_number.value) << ", mu = "
                        << fmt(s.friction.value) << " +- " << fmt(s.friction.standard_error, 2)
                        << ", phi = " << fmt(s.solid_fraction.value) << ", P = " << fmt(s.pressure.value)
                        << " Pa, strain " << fmt(gamma * (sys.time() - t0)) << " in "
                        << format_duration(seconds) << "\n";
              io::Json row = io::Json::object();
              row["target_inertial_number"]   = I_target;
              row["inertial_number"]          = s.inertial_number.value;
              row["friction"]                 = s.friction.value;
              row["friction_standard_error"]  = s.friction.standard_error;
              row["solid_fraction"]           = s.solid_fraction.value;
              row["pressure_Pa"]              = s.pressure.value;
              row["wall_speed_m_per_s"]       = V;
              row["strain_run"]               = gamma * (sys.time() - t0);
              row["steps"]                    = double(sys.step_count());
              row["wall_time_s"]              = seconds;
              rates.push_back(row);
            }
        }
      catch (const Interrupted &)
        {
          write_interrupted();
          throw;
        }

      const calibration::CalibrationResult result = calibration::calibrate(samples, grains, source.str());
      calibration::FragmentOptions          fo;
      if (c.reference_shear_rate > 0.0)
        fo.reference = calibration::ReferenceState{c.reference_shear_rate, c.reference_pressure};
      io::Json &summary = ctx.summary();
      const io::Json cal = calibration::calibration_summary(result, fo);
      for (const auto &[key, value] : cal.members())
        summary[key] = value;
      summary["rates"]            = rates;
      summary["n_mobile_spheres"] = double(n_mobile);
      summary["time_step_s"]      = dt;
      summary["stiffness_number"] = k_contact / (c.pressure * d); // Hertz: tangent k at F = P d²
      summary["contact_law"]      = contact_law;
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
  } // namespace

  std::unique_ptr<Scene> make_dem_shear_cell_scene() { return std::make_unique<DemShearCellScene>(); }
} // namespace granular
