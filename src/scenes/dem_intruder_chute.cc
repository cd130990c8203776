// Scene `dem_intruder_chute`: the lift on one intruder in a dense chute
// flow (thesis ch. 5, Fig. 5.1): the periodic rough-based chute of
// dem/chute.h runs to steady state (the reference run, state 0), the
// Heaviside CG pressure P_0 and temperature T_0 are averaged at the
// anchor height y_0; then the bed particle nearest the anchor is grown
// (or shrunk) into the intruder (d_I, ρ_I) held on a virtual spring
// F_s = −k (y − y_0) e_y along the bed normal only, free along the flow.
// After a relaxation the spring's mean extension over a window gives the
// lift F_lift = −(F_s + F_g), with its standard error over sub-windows, and
// the CG P_1, T_1 at the intruder give ΔP/P_0 and ΔT/T_0 for the
// segregation module's lift model (Eq. 5.33) and the comparison models
// (docs/theory/segregation.md, "The chute scene"). The run is those
// phases, one member each of ChuteIntruderRun; the CG and the figures are
// segregation/chute_lift_measurement.h, the spring and the growth
// dem/intruder_spring.h, the snapshots dem/particle_series.h.
#include <granular/calibration/steady_state.h>
#include <granular/core/errors.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/dem/chute.h>
#include <granular/dem/intruder_spring.h>
#include <granular/dem/parameters.h>
#include <granular/dem/particle_series.h>
#include <granular/dem/system.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>
#include <granular/segregation/chute_lift_measurement.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <random>
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;
    using dem::Vector3;

    const std::string section = "DEM intruder chute";

    /// Reduced from the thesis' 20 d x 20 d x 40 d (Fig. 5.1) for 2 cores.
    const dem::ChuteGeometry chute_defaults{10, 10, 20, 25};

    struct IntruderChuteParameters
    {
      dem::ChuteGeometry geometry = chute_defaults;
      double size_ratio = 2, density_ratio = 1;     // d_I/d_p, ρ_I/ρ_p
      double height = 10;                           // [d] anchor y_0 above the base
      double stiffness = 80;                        // [N/m]
      double output_interval = 1, minimum_time = 60, maximum_time = 600, check_interval = 10; // [sqrt(d/g)]
      double reference_time = 100, growth_time = 5, relaxation_time = 20, intruder_time = 200;
      double averaging_interval = 0.5, sampling_interval = 0.02; // [sqrt(d/g)]
      unsigned sub_windows = 10;
      unsigned seed = 1;
    };

    class DemIntruderChuteScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      IntruderChuteParameters   c;
      dem::DemParameters dem_prm;
    };

    void DemIntruderChuteScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection(section);
      dem::declare_chute_geometry(prm, chute_defaults);
      prm.declare_entry("Intruder diameter ratio", "2", Patterns::Double(),
                        "[-] d_I/d_p, intruder over bed-particle (species 1) diameter (thesis ch. 5: "
                        "1 to 8). > 0; the intruder with its temperature CG sphere (radius r_I + d_p) "
                        "must fit in the periodic box and in the layer around the Intruder height.");
      prm.declare_entry("Intruder density ratio", "1", Patterns::Double(),
                        "[-] rho_I/rho_p, > 0 (thesis Fig. 5.12-5.13: 0.5 to 2). The intruder is "
                        "a second species with the bed's restitution and friction.");
      prm.declare_entry("Intruder height", "10", Patterns::Double(0, 500),
                        "[d] Anchor y_0 of the spring above the base level (thesis: h_c/2 = 20 d).");
      prm.declare_entry("Spring stiffness", "80", Patterns::Double(),
                        "[N/m] k of the virtual spring F_s = -k (y - y_0), along the bed normal only "
                        "(thesis: 80 N/m; the lift does not depend on it). > 0.");
      prm.declare_entry("Output interval", "1", Patterns::Double(1e-3, 1e3),
                        "[sqrt(d/g)] Time between two points of the mean-velocity and kinetic-energy "
                        "series that the steady-state detector reads (reference run).");
      prm.declare_entry("Minimum time", "60", Patterns::Double(0, 1e6),
                        "[sqrt(d/g)] Time run before steady state is tested.");
      prm.declare_entry("Maximum time", "600", Patterns::Double(1, 1e7),
                        "[sqrt(d/g)] Time limit of the run to steady state (exit 3 beyond).");
      prm.declare_entry("Check interval", "10", Patterns::Double(1e-3, 1e6),
                        "[sqrt(d/g)] Time between two steady-state tests.");
      prm.declare_entry("Reference averaging time", "100", Patterns::Double(1e-3, 1e6),
                        "[sqrt(d/g)] Window of the reference run (no intruder) over which P_0 and "
                        "T_0 are averaged at the anchor height.");
      prm.declare_entry("Growth time", "5", Patterns::Double(0, 1e4),
                        "[sqrt(d/g)] Time over which the bed particle nearest the anchor grows "
                        "(in 50 steps of radius) into the intruder (0: at once; a smaller intruder "
                        "is always made at once).");
      prm.declare_entry("Relaxation time", "20", Patterns::Double(0, 1e6),
                        "[sqrt(d/g)] Time after the growth before the intruder window starts.");
      prm.declare_entry("Intruder averaging time", "200", Patterns::Double(1e-3, 1e6),
                        "[sqrt(d/g)] Window of the intruder run over which the spring force, P_1 "
                        "and T_1 are averaged (thesis: 5 runs of 50 s = 2200 sqrt(d/g) each).");
      prm.declare_entry("Averaging interval", "0.5", Patterns::Double(1e-4, 1e3),
                        "[sqrt(d/g)] Time between two CG frames of either window.");
      prm.declare_entry("Sampling interval", "0.02", Patterns::Double(1e-5, 1e3),
                        "[sqrt(d/g)] Time between two samples of the intruder's height (the spring "
                        "force series).");
      prm.declare_entry("Sub-windows", "10", Patterns::Integer(4, 1000),
                        "[-] Batches of each window for the standard errors (batch means).");
      prm.declare_entry("Seed", "1", Patterns::Integer(0, 1 << 30), "[-] Random seed.");
      prm.leave_subsection();
      dem::DemParameters::declare_parameters(prm);
    }

    std::string fmt(double x, int precision = 4)
    {
      std::ostringstream s;
      s << std::setprecision(precision) << x;
      return s.str();
    }

    void DemIntruderChuteScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection(section);
      c.geometry           = dem::parse_chute_geometry(prm, section);
      c.size_ratio         = prm.get_double("Intruder diameter ratio");
      c.density_ratio      = prm.get_double("Intruder density ratio");
      c.height             = prm.get_double("Intruder height");
      c.stiffness          = prm.get_double("Spring stiffness");
      c.output_interval    = prm.get_double("Output interval");
      c.minimum_time       = prm.get_double("Minimum time");
      c.maximum_time       = prm.get_double("Maximum time");
      c.check_interval     = prm.get_double("Check interval");
      c.reference_time     = prm.get_double("Reference averaging time");
      c.growth_time        = prm.get_double("Growth time");
      c.relaxation_time    = prm.get_double("Relaxation time");
      c.intruder_time      = prm.get_double("Intruder averaging time");
      c.averaging_interval = prm.get_double("Averaging interval");
      c.sampling_interval  = prm.get_double("Sampling interval");
      c.sub_windows        = unsigned(prm.get_integer("Sub-windows"));
      c.seed               = unsigned(prm.get_integer("Seed"));
      prm.leave_subsection();
      dem_prm.parse_parameters(prm);

      const std::string s = section + "/";
      if (!(c.stiffness > 0.0) || !std::isfinite(c.stiffness))
        throw InputError(s + "Spring stiffness = " + fmt(c.stiffness) + " N/m: must be > 0");
      if (!(c.density_ratio > 0.0) || !std::isfinite(c.density_ratio))
        throw InputError(s + "Intruder density ratio = " + fmt(c.density_ratio) + ": must be > 0");
      if (!(c.size_ratio > 0.0) || !std::isfinite(c.size_ratio))
        throw InputError(s + "Intruder diameter ratio = " + fmt(c.size_ratio) + ": must be > 0");
      if (dem_prm.settings.dimension != 3)
        throw InputError("DEM/Dimension: dem_intruder_chute is a 3D scene (got " +
                         std::to_string(dem_prm.settings.dimension) + ")");
      if (dem_prm.species.size() != 1)
        throw InputError("DEM/Number of species: dem_intruder_chute takes one species, the bed's (the "
                         "intruder is made from it with the Intruder density ratio)");
      if (!(dem_prm.settings.gravity.norm() > 0.0))
        throw InputError("DEM/Gravity: dem_intruder_chute needs gravity");
      if (!(c.geometry.inclination > 0.0))
        throw InputError(s + "Inclination = " + fmt(c.geometry.inclination) + " deg: must be > 0");
      if (!(c.maximum_time > c.minimum_time))
        throw InputError(s + "Maximum time (" + fmt(c.maximum_time) + ") must exceed Minimum time (" +
                         fmt(c.minimum_time) + ")");
      if ((c.maximum_time - 0.5 * c.minimum_time) / c.output_interval < 80)
        throw InputError(s + "Output interval: the steady-state test needs Maximum time / Output interval "
                         "above 80");
      // In units of d_p: the temperature CG sphere (radius r_I + d_p) plus
      // half the longest branch (r_I + r_max) must stay below half the
      // period (cg/coarse_grainer.h), and the sphere inside the layer with
      // a diameter to spare below and above.
      const double D = c.size_ratio, r_max = 0.5 * (1.0 + dem_prm.sizes[0].polydispersity);
      const double reach = 0.5 * D + 1.0 + 0.5 * (0.5 * D + r_max);
      const double L_min = std::min(c.geometry.length, c.geometry.width);
      if (!(reach < 0.5 * L_min))
        throw InputError(s + "Intruder diameter ratio = " + fmt(D) + ": the intruder is too large for the box (" +
                         fmt(c.geometry.length) + " d x " + fmt(c.geometry.width) +
                         " d): its temperature CG sphere of radius r_I + d_p plus half a branch (" + fmt(reach) +
                         " d) must stay below half of Length and Width");
      if (!(c.height - (0.5 * D + 1.0) >= 1.0 && c.height + 0.5 * D + 1.0 <= c.geometry.depth - 1.0))
        throw InputError(s + "Intruder diameter ratio = " + fmt(D) + " at Intruder height = " + fmt(c.height) +
                         " d: the intruder and its CG sphere (radius " + fmt(0.5 * D + 1.0) +
                         " d) must lie 1 d above the base and 1 d below the nominal Depth (" +
                         fmt(c.geometry.depth) + " d)");
      if (!(c.intruder_time / c.averaging_interval >= c.sub_windows &&
            c.reference_time / c.averaging_interval >= c.sub_windows))
        throw InputError(s + "Averaging interval: each window needs at least Sub-windows (" +
                         std::to_string(c.sub_windows) + ") CG frames");
    }

    /// The chute with the intruder's species: 0 the bed's, 1 the intruder's
    /// (the bed's material, density ρ_I); random numbers from `seed`.
    dem::Chute build_intruder_chute(const IntruderChuteParameters &c, const dem::DemParameters &dem_prm)
    {
      std::mt19937_64            rng(c.seed);
      std::vector<dem::Material> species = dem_prm.species;
      species.push_back(species[0]);
      species[1].density = c.density_ratio * dem_prm.species[0].density;
      return dem::build_chute(c.geometry, species, dem_prm.sizes[0], dem_prm.springs, dem_prm.model,
                              dem_prm.settings, rng);
    }

    /// One run of the scene, phase by phase (DemIntruderChuteScene::run
    /// calls them in order): the chute and what each phase hands on.
    class ChuteIntruderRun
    {
    public:
      /// Builds the chute and writes the first snapshot.
      ChuteIntruderRun(const IntruderChuteParameters &c, const dem::DemParameters &dem_prm, RunContext &ctx);
      /// The reference run (no intruder) to steady U(t) and KE(t); exit 3 if none.
      void run_to_steady_state();
      /// P_0, T_0 and the depth profile at the anchor height, no intruder.
      void reference_window();
      /// The bed particle nearest the anchor, on the spring, grown into the intruder.
      void grow_intruder();
      /// Spring samples only, until the intruder window.
      void relax();
      /// Spring samples and CG frames at the intruder.
      void intruder_window();
      /// The figures of both windows.
      segregation::ChuteLift analyse() const;
      /// summary.json's figures, the CSV series and the spring plot.
      void write_outputs(const segregation::ChuteLift &lift);
      /// The figures in the log.
      void log_figures(const segregation::ChuteLift &lift);

    private:
      std::size_t steps_for(double interval) const
      {
        return std::max<std::size_t>(1, std::size_t(std::round(interval * tau / sys.time_step())));
      }
      void check_lost(const char *phase) const
      {
        if (!sys.lost_particles().empty())
          throw NumericalFailure("dem_intruder_chute: particle " + std::to_string(sys.lost_particles().front()) +
                                 " left the box during the " + phase);
      }
      void           snapshot() { snapshots.add(sys.time(), sys.particles()); }
      dem::FlowState record_flow(double phase);
      double         sample_spring(double phase);
      void           write_summary(const segregation::ChuteLift &lift);
      void           write_files(const segregation::ChuteLift &lift);

      const IntruderChuteParameters   &c;
      const dem::DemParameters &dem_prm;
      RunContext               &ctx;
      const double              d, rho_p, g_y, tau, d_I;
      dem::Chute                chute;
      dem::DemSystem           &sys;
      const double              z0; ///< the anchor's height y_0 [m]
      dem::ParticleSeries       snapshots;
      segregation::ChuteProbes  probes;
      io::Table                 series, frames, spring_table;
      std::vector<double>       ts, Us, kes;
      calibration::SteadyState  su, sk;
      double                    t_steady = 0, t_window0 = 0, dt = 0, seed_distance = 0;
      dem::IntruderSpring       spring;
      segregation::ChuteLiftSamples samples;
    };

    ChuteIntruderRun::ChuteIntruderRun(const IntruderChuteParameters &c, const dem::DemParameters &dem_prm, RunContext &ctx)
      : c(c)
      , dem_prm(dem_prm)
      , ctx(ctx)
      , d(dem_prm.sizes[0].diameter)
      , rho_p(dem_prm.species[0].density)
      , g_y(dem_prm.settings.gravity.norm() * std::cos(c.geometry.inclination * M_PI / 180.0))
      , tau(std::sqrt(d / dem_prm.settings.gravity.norm()))
      , d_I(c.size_ratio * d)
      , chute(build_intruder_chute(c, dem_prm))
      , sys(chute.system)
      , z0(chute.base.mean_top + c.height * d)
      , snapshots(ctx.output_dir(), "dem-intruder-chute.pvd", ctx.is_root())
      , probes({d, d_I, chute.length, chute.width, z0, g_y})
      , series({"time_s", "time_tau", "phase", "mean_velocity_m_per_s", "kinetic_energy_J_per_kg"})
      , frames({"time_s", "time_tau", "phase", "P_Pa", "T_J", "x_m", "y_m", "z_m"})
      , spring_table({"time_s", "time_tau", "phase", "height_above_anchor_m", "spring_force_N", "x_m", "y_m"})
    {
      ctx.log() << "dem_intruder_chute: " << chute.n_mobile << " spheres over " << chute.base.count
                << " glued base spheres, theta = " << c.geometry.inclination << " deg; intruder d_I/d_p = "
                << c.size_ratio << ", rho_I/rho_p = " << c.density_ratio << ", spring k = " << c.stiffness
                << " N/m at y_0 = " << c.height << " d above the base\n";
      snapshot();
    }

    dem::FlowState ChuteIntruderRun::record_flow(double phase)
    {
      const dem::FlowState f = dem::mean_flow_state(sys.particles());
      series.add_row({sys.time(), sys.time() / tau, phase, f.mean_velocity, f.kinetic_energy});
      return f;
    }

    double ChuteIntruderRun::sample_spring(double phase)
    {
      const auto  &p = sys.particles();
      const double e = spring.extension(p);
      spring_table.add_row({sys.time(), sys.time() / tau, phase, e, -c.stiffness * e, p.x[spring.particle].x(),
                            p.x[spring.particle].y()});
      return e;
    }

    void ChuteIntruderRun::run_to_steady_state()
    {
      Progress   progress("dem_intruder_chute to steady state", c.maximum_time, ctx.is_root());
      const bool steady = calibration::run_until_steady(
        [&] {
          sys.run(steps_for(c.output_interval));
          check_lost("run to steady state");
          const dem::FlowState f = record_flow(0);
          ts.push_back(sys.time());
          Us.push_back(f.mean_velocity);
          kes.push_back(f.kinetic_energy);
          progress.update(sys.time() / tau, "U = " + fmt(f.mean_velocity) + " m/s");
          return sys.time() / tau;
        },
        [&] {
          su = calibration::detect_steady_state(ts, Us);
          sk = calibration::detect_steady_state(ts, kes);
          return su.steady && sk.steady;
        },
        {c.minimum_time, c.check_interval, c.maximum_time});
      if (!steady)
        {
          if (ctx.is_root())
            series.write_csv(ctx.path("dem-intruder-chute-series.csv"));
          throw NumericalFailure("dem_intruder_chute: no steady state within Maximum time = " + fmt(c.maximum_time) +
                                 " sqrt(d/g). Diagnostics:\n  mean velocity: " + su.diagnostics +
                                 "\n  kinetic energy: " + sk.diagnostics);
        }
      progress.finish("steady: U = " + fmt(su.mean) + " m/s");
      t_steady = sys.time();
      ctx.log() << "  steady at t = " << fmt(t_steady / tau) << " sqrt(d/g): U = " << fmt(su.mean) << " +- "
                << fmt(su.standard_error, 2) << " m/s\n";
    }

    void ChuteIntruderRun::reference_window()
    {
      const std::size_t n_frames = std::size_t(std::round(c.reference_time / c.averaging_interval));
      Progress          progress("dem_intruder_chute reference window", double(n_frames), ctx.is_root());
      for (std::size_t k = 0; k < n_frames; ++k)
        {
          sys.run(steps_for(c.averaging_interval));
          check_lost("reference window");
          record_flow(1);
          const segregation::ChuteReferenceFrame f = probes.reference(sys);
          samples.add(f);
          frames.add_row({sys.time(), sys.time() / tau, 1, f.pressure, f.temperature, 0, 0, z0});
          progress.update(double(k + 1), "P_0 = " + fmt(f.pressure) + " Pa");
        }
      progress.finish();
      snapshot();
    }

    void ChuteIntruderRun::grow_intruder()
    {
      spring.particle  = dem::nearest_moving_particle(sys, Vector3(0.5 * chute.length, 0.5 * chute.width, z0),
                                                      &seed_distance);
      spring.anchor    = Vector3(0.5 * chute.length, 0.5 * chute.width, z0);
      spring.stiffness = c.stiffness;
      dem::attach_spring(sys, spring);
      const unsigned stages = c.growth_time > 0 ? 50 : 1;
      dem::grow_particle(sys, spring.particle, 1, 0.5 * d_I, stages, [&] {
        sys.run(steps_for(c.growth_time / stages));
        check_lost("growth of the intruder");
        sample_spring(2);
      });
      dt = sys.time_step();
      ctx.log() << "  intruder grown from particle " << spring.particle << " (" << fmt(seed_distance / d, 3)
                << " d from the anchor) to d_I = " << fmt(d_I) << " m; dt = " << dt << " s\n";
    }

    void ChuteIntruderRun::relax()
    {
      const std::size_t n = std::size_t(std::round(c.relaxation_time / c.sampling_interval));
      for (std::size_t k = 0; k < n; ++k)
        {
          sys.run(steps_for(c.sampling_interval));
          sample_spring(3);
        }
      check_lost("relaxation");
    }

    void ChuteIntruderRun::intruder_window()
    {
      t_window0                   = sys.time();
      const std::size_t n_frames  = std::size_t(std::round(c.intruder_time / c.averaging_interval));
      const std::size_t per_frame = std::max<std::size_t>(
        1, std::size_t(std::round(c.averaging_interval / c.sampling_interval)));
      Progress progress("dem_intruder_chute intruder window", double(n_frames), ctx.is_root());
      for (std::size_t k = 0; k < n_frames; ++k)
        {
          for (std::size_t m = 0; m < per_frame; ++m)
            {
              sys.run(steps_for(c.averaging_interval / double(per_frame)));
              samples.extension.push_back(sample_spring(4));
            }
          check_lost("intruder window");
          record_flow(4);
          const segregation::ChuteIntruderFrame f = probes.at_intruder(sys, spring.particle);
          samples.add(f);
          const Eigen::Vector3d &at = f.position;
          frames.add_row({sys.time(), sys.time() / tau, 4, f.pressure, f.temperature, at.x(), at.y(), at.z()});
          progress.update(double(k + 1),
                          "height " + fmt((at.z() - z0) / d, 3) + " d, P_1 = " + fmt(f.pressure) + " Pa");
        }
      progress.finish();
      snapshot();
    }

    segregation::ChuteLift ChuteIntruderRun::analyse() const
    {
      return segregation::chute_lift(samples, {d, rho_p, g_y, c.size_ratio, c.density_ratio, c.stiffness,
                                               c.sub_windows});
    }

    void ChuteIntruderRun::write_outputs(const segregation::ChuteLift &lift)
    {
      write_summary(lift);
      if (ctx.is_root())
        write_files(lift);
    }

    void ChuteIntruderRun::write_summary(const segregation::ChuteLift &r)
    {
      io::Json &s = ctx.summary();
      if (r.intruder_solid_fraction_fit)
        {
          s["intruder_solid_fraction_fit"]              = *r.intruder_solid_fraction_fit;
          s["lift_normalised_van_der_vaart"]            = *r.lift_van_der_vaart;
          s["lift_normalised_van_der_vaart_thesis_fit"] = *r.lift_van_der_vaart_thesis_fit;
        }
      s["n_spheres"]                            = double(chute.n_mobile);
      s["n_base_spheres"]                       = double(chute.base.count);
      s["inclination_deg"]                      = c.geometry.inclination;
      s["size_ratio"]                           = c.size_ratio;
      s["density_ratio"]                        = c.density_ratio;
      s["spring_stiffness_N_per_m"]             = c.stiffness;
      s["anchor_height_d"]                      = c.height;
      s["time_step_s"]                          = dt;
      s["time_unit_s"]                          = tau;
      s["steady_detected_tau"]                  = t_steady / tau;
      s["mean_velocity_m_per_s"]                = su.mean;
      s["intruder_window_tau"]                  = (sys.time() - t_window0) / tau;
      s["spring_samples"]                       = double(samples.extension.size());
      s["sub_windows"]                          = double(c.sub_windows);
      s["extension_mean_d"]                     = r.extension.mean / d;
      s["extension_standard_error_d"]           = r.extension.standard_error / d;
      s["spring_force_N"]                       = r.spring_force;
      s["spring_force_standard_error_N"]        = r.spring_force_standard_error;
      s["spring_force_batch_lag1"]              = r.extension.lag1_correlation;
      s["intruder_weight_N"]                    = r.weight;
      s["lift_force_N"]                         = r.lift;
      s["lift_normalised"]                      = r.lift_normalised;
      s["lift_normalised_standard_error"]       = r.lift_normalised_standard_error;
      s["lift_over_rho_p_g_V"]                  = r.lift_over_bed_weight;
      s["intruder_rises"]                       = r.lift_normalised > 1.0 ? 1.0 : 0.0;
      s["cg_radius_stress_d"]                   = probes.stress_radius() / d;
      s["cg_radius_temperature_d"]              = probes.temperature_radius() / d;
      s["pressure_reference_Pa"]                = r.P0.mean;
      s["pressure_reference_standard_error_Pa"] = r.P0.standard_error;
      s["pressure_overburden_Pa"]               = r.overburden;
      s["temperature_reference_J"]              = r.T0.mean;
      s["pressure_intruder_Pa"]                 = r.P1.mean;
      s["temperature_intruder_J"]               = r.T1.mean;
      s["pressure_change_relative"]             = r.perturbation.pressure_change;
      s["pressure_change_standard_error"]       = r.pressure_change_standard_error;
      s["temperature_change_relative"]          = r.perturbation.temperature_change;
      s["temperature_change_standard_error"]    = r.temperature_change_standard_error;
      s["lift_normalised_model"]                = r.lift_model;
      s["lift_normalised_jing"]                 = r.lift_jing;
      s["lift_normalised_classic_archimedes"]   = r.lift_classic_archimedes;
      s["neutral_density_ratio_model"]          = r.neutral_density_ratio ? *r.neutral_density_ratio : 0.0;
      s["solid_fraction_at_anchor"]             = r.solid_fraction;
      s["shear_rate_at_anchor_per_s"]           = r.shear_rate;
      s["friction_at_anchor"]                   = r.friction;
      s["inertial_number_at_anchor"]            = r.inertial_number;
      s["snapshots"]                            = double(snapshots.count());
    }

    void ChuteIntruderRun::write_files(const segregation::ChuteLift &r)
    {
      series.write_csv(ctx.path("dem-intruder-chute-series.csv"));
      spring_table.write_csv(ctx.path("dem-intruder-chute-spring.csv"));
      frames.write_csv(ctx.path("dem-intruder-chute-cg.csv"));
      std::vector<double> t_sp, f_sp;
      const auto          tcol = spring_table.column("time_tau"), fcol = spring_table.column("spring_force_N");
      for (std::size_t k = 0; k < tcol.size(); ++k)
        {
          t_sp.push_back(tcol[k]);
          f_sp.push_back(fcol[k] / r.weight);
        }
      const std::vector<double> t_line    = {t_window0 / tau, sys.time() / tau};
      const std::vector<double> mean_line = {r.spring_force / r.weight, r.spring_force / r.weight};
      // The model's net force on the spring: F_s = m_I g_y (1 − model).
      const std::vector<double> model_line = {1.0 - r.lift_model, 1.0 - r.lift_model};
      io::Plot plot("Intruder d_I/d_p = " + fmt(c.size_ratio, 3) + ", rho_I/rho_p = " + fmt(c.density_ratio, 3) +
                      ", k = " + fmt(c.stiffness, 3) + " N/m",
                    "t / sqrt(d/g)", "spring force / (m_I g cos theta)");
      plot.add({"spring force -k (y - y_0)", t_sp, f_sp, "-"})
        .add({"window mean " + fmt(r.spring_force / r.weight, 3) + " +- " + fmt(r.lift_normalised_standard_error, 2),
              t_line, mean_line, "--"})
        .add({"model Eq. 5.33: 1 - F_lift/(m_I g_y)", t_line, model_line, ":"});
      plot.write_png(ctx.path("dem-intruder-chute-spring.png"));
    }

    void ChuteIntruderRun::log_figures(const segregation::ChuteLift &r)
    {
      const double lift_norm = r.lift_normalised;
      ctx.log() << "  spring force " << fmt(r.spring_force) << " +- " << fmt(r.spring_force_standard_error, 2)
                << " N; F_lift/(m_I g_y) = " << fmt(lift_norm) << " +- " << fmt(r.lift_normalised_standard_error, 2)
                << " (" << (lift_norm > 1 ? "rises" : "sinks") << ")\n  dP/P_0 = "
                << fmt(r.perturbation.pressure_change) << " +- " << fmt(r.pressure_change_standard_error, 2)
                << ", dT/T_0 = " << fmt(r.perturbation.temperature_change) << " +- "
                << fmt(r.temperature_change_standard_error, 2) << "; model (Eq. 5.33) " << fmt(r.lift_model)
                << ", Jing " << fmt(r.lift_jing) << ", phi rho_p/rho_I " << fmt(r.lift_classic_archimedes) << "\n";
    }

    void DemIntruderChuteScene::run(RunContext &ctx)
    {
      const auto       t_wall0 = std::chrono::steady_clock::now();
      ChuteIntruderRun chute_run(c, dem_prm, ctx);
      chute_run.run_to_steady_state();
      chute_run.reference_window();
      chute_run.grow_intruder();
      chute_run.relax();
      chute_run.intruder_window();
      const segregation::ChuteLift lift = chute_run.analyse();
      chute_run.write_outputs(lift);
      ctx.summary()["wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
      chute_run.log_figures(lift);
    }
  } // namespace

  std::unique_ptr<Scene> make_dem_intruder_chute_scene() { return std::make_unique<DemIntruderChuteScene>(); }
} // namespace granular
