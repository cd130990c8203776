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
// (docs/theory/segregation.md, "The chute scene").
#include <granular/calibration/dem_snapshot.h>
#include <granular/calibration/steady_state.h>
#include <granular/cg/coarse_grainer.h>
#include <granular/core/errors.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/dem/chute.h>
#include <granular/dem/parameters.h>
#include <granular/dem/snapshot_writers.h>
#include <granular/dem/system.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>
#include <granular/io/pvd.h>
#include <granular/segregation/buoyancy.h>
#include <granular/segregation/jing_buoyancy.h>
#include <granular/segregation/neutral_buoyancy.h>
#include <granular/segregation/saffman_lift.h>
#include <granular/segregation/thermal_lift.h>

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

    struct IntruderSettings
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
      IntruderSettings   c;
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

    /// Mean and batch-means standard error of a whole series.
    calibration::BatchMeans window_mean(const std::vector<double> &y, unsigned batches)
    {
      return calibration::batch_means(y, 0, y.size(), batches);
    }

    void DemIntruderChuteScene::run(RunContext &ctx)
    {
      const auto   t_wall0 = std::chrono::steady_clock::now();
      const double d = dem_prm.sizes[0].diameter, rho_p = dem_prm.species[0].density;
      const double g = dem_prm.settings.gravity.norm(), theta = c.geometry.inclination * M_PI / 180.0;
      const double g_y = g * std::cos(theta), tau = std::sqrt(d / g);
      const double d_I = c.size_ratio * d, r_I = 0.5 * d_I, rho_I = c.density_ratio * rho_p;
      const double V_I = M_PI / 6.0 * d_I * d_I * d_I, weight = rho_I * g_y * V_I;
      std::mt19937_64 rng(c.seed);

      // Species 0 the bed's, 1 the intruder's (the bed's material, density ρ_I).
      std::vector<dem::Material> species = dem_prm.species;
      species.push_back(species[0]);
      species[1].density = rho_I;
      dem::Chute      chute = dem::build_chute(c.geometry, species, dem_prm.sizes[0], dem_prm.springs, dem_prm.model,
                                               dem_prm.settings, rng);
      dem::DemSystem &sys   = chute.system;
      const double    z_base = chute.base.mean_top, z0 = z_base + c.height * d;
      const double    Lx = chute.length, Ly = chute.width;
      const auto     &p = sys.particles();
      ctx.log() << "dem_intruder_chute: " << chute.n_mobile << " spheres over " << chute.base.count
                << " glued base spheres, theta = " << c.geometry.inclination << " deg; intruder d_I/d_p = "
                << c.size_ratio << ", rho_I/rho_p = " << c.density_ratio << ", spring k = " << c.stiffness
                << " N/m at y_0 = " << c.height << " d above the base\n";

      std::filesystem::create_directories(ctx.path("snapshots"));
      io::PvdCollection pvd(ctx.path("dem-intruder-chute.pvd"));
      int  n_snapshots = 0;
      auto snapshot    = [&] {
        if (!ctx.is_root())
          return;
        const std::string name = "snapshots/particles_" + std::to_string(n_snapshots++) + ".vtu";
        dem::write_vtu(ctx.path(name), p);
        pvd.add(sys.time(), name);
      };
      snapshot();
      auto steps_for = [&](double interval) {
        return std::max<std::size_t>(1, std::size_t(std::round(interval * tau / sys.time_step())));
      };
      auto check_lost = [&](const char *phase) {
        if (!sys.lost_particles().empty())
          throw NumericalFailure("dem_intruder_chute: particle " + std::to_string(sys.lost_particles().front()) +
                                 " left the box during the " + phase);
      };

      // --- reference run to steady state (U(t), KE(t)).
      io::Table           series({"time_s", "time_tau", "phase", "mean_velocity_m_per_s", "kinetic_energy_J_per_kg"});
      std::vector<double> ts, Us, kes;
      calibration::SteadyState su, sk;
      auto record_flow = [&](double phase) {
        const dem::FlowState f = dem::mean_flow_state(p);
        series.add_row({sys.time(), sys.time() / tau, phase, f.mean_velocity, f.kinetic_energy});
        return f;
      };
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
            throw NumericalFailure("dem_intruder_chute: no steady state within Maximum time = " +
                                   fmt(c.maximum_time) + " sqrt(d/g). Diagnostics:\n  mean velocity: " +
                                   su.diagnostics + "\n  kinetic energy: " + sk.diagnostics);
          }
        progress.finish("steady: U = " + fmt(su.mean) + " m/s");
      }
      const double t_steady = sys.time();
      ctx.log() << "  steady at t = " << fmt(t_steady / tau) << " sqrt(d/g): U = " << fmt(su.mean) << " +- "
                << fmt(su.standard_error, 2) << " m/s\n";

      // --- CG with the thesis' radii (Heaviside spheres): w = (d_I + d_p)/2
      // for the stress, w = r_I + d_p for the temperature; and a Gaussian
      // depth profile at y_0 (w = d_p/2, as dem_chute) for φ, γ̇ and μ.
      auto heaviside = [](double w) {
        cg::CoarseGrainingOptions o;
        o.kernel = cg::KernelType::heaviside;
        o.width  = w;
        return o;
      };
      const double w_P = 0.5 * (d_I + d), w_T = r_I + d;
      std::vector<Eigen::Vector3d> reference_points;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
          reference_points.emplace_back((0.25 + 0.5 * a) * Lx, (0.25 + 0.5 * b) * Ly, z0);
      const cg::CoarseGrainer ref_P(heaviside(w_P), cg::EvaluationSet::at_points(reference_points));
      const cg::CoarseGrainer ref_T(heaviside(w_T), cg::EvaluationSet::at_points(reference_points));
      cg::CoarseGrainingOptions go;
      go.kernel            = cg::KernelType::gaussian;
      go.width             = 0.5 * d;
      go.velocity_gradient = true;
      const cg::CoarseGrainer profile(go, cg::EvaluationSet::profile_at(2, {z0}));

      io::Table frames({"time_s", "time_tau", "phase", "P_Pa", "T_J", "x_m", "y_m", "z_m"});
      std::vector<double> P0s, T0s, phis, rates, mus, Ps_profile, overburden;
      {
        const std::size_t n_frames = std::size_t(std::round(c.reference_time / c.averaging_interval));
        Progress          progress("dem_intruder_chute reference window", double(n_frames), ctx.is_root());
        for (std::size_t k = 0; k < n_frames; ++k)
          {
            sys.run(steps_for(c.averaging_interval));
            check_lost("reference window");
            record_flow(1);
            const cg::Snapshot snap = calibration::dem_snapshot(sys);
            double             P = 0, T = 0;
            for (const cg::Fields &f : ref_P.evaluate(snap))
              P += f.pressure() / double(reference_points.size());
            for (const cg::Fields &f : ref_T.evaluate(snap))
              T += f.temperature / double(reference_points.size());
            P0s.push_back(P);
            T0s.push_back(T);
            frames.add_row({sys.time(), sys.time() / tau, 1, P, T, 0, 0, z0});
            const cg::Fields pf = profile.evaluate(snap).front();
            phis.push_back(pf.solid_fraction);
            rates.push_back(pf.velocity_gradient(0, 2));
            // Compressive-positive σ, τ = −σ_xz (dem_chute's convention).
            mus.push_back(-pf.stress()(0, 2) / pf.pressure());
            Ps_profile.push_back(pf.pressure());
            double m_above = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
              if (p.moving(i) && p.x[i].z() > z0)
                m_above += p.mass[i];
            overburden.push_back(m_above * g_y / (Lx * Ly));
            progress.update(double(k + 1), "P_0 = " + fmt(P) + " Pa");
          }
        progress.finish();
      }
      snapshot();

      // --- the intruder: the bed particle nearest the anchor, on the spring.
      std::size_t intruder = p.size();
      double      best     = 0;
      const Vector3 target(0.5 * Lx, 0.5 * Ly, z0);
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.moving(i))
          {
            const double dist = sys.domain().minimum_image(p.x[i] - target).norm();
            if (intruder == p.size() || dist < best)
              {
                intruder = i;
                best     = dist;
              }
          }
      const double k_s = c.stiffness;
      sys.set_external_force([intruder, k_s, z0](const dem::ParticleSet &ps, std::size_t i, double) {
        return i == intruder ? Vector3(0.0, 0.0, -k_s * (ps.x[i].z() - z0)) : Vector3::Zero();
      });
      io::Table spring({"time_s", "time_tau", "phase", "height_above_anchor_m", "spring_force_N", "x_m", "y_m"});
      std::vector<double> extension;
      auto sample_spring = [&](double phase) {
        const double e = p.x[intruder].z() - z0;
        spring.add_row({sys.time(), sys.time() / tau, phase, e, -k_s * e, p.x[intruder].x(), p.x[intruder].y()});
        return e;
      };
      const double r_start = p.radius[intruder];
      const int    n_growth = r_I > r_start && c.growth_time > 0 ? 50 : 1;
      for (int j = 1; j <= n_growth; ++j)
        {
          sys.resize_particle(intruder, 1, r_start + (r_I - r_start) * double(j) / double(n_growth));
          if (n_growth > 1)
            {
              sys.run(steps_for(c.growth_time / n_growth));
              check_lost("growth of the intruder");
              sample_spring(2);
            }
        }
      const double dt = sys.time_step();
      {
        const std::size_t n = std::size_t(std::round(c.relaxation_time / c.sampling_interval));
        for (std::size_t k = 0; k < n; ++k)
          {
            sys.run(steps_for(c.sampling_interval));
            sample_spring(3);
          }
        check_lost("relaxation");
      }
      ctx.log() << "  intruder grown from particle " << intruder << " (" << fmt(best / d, 3)
                << " d from the anchor) to d_I = " << fmt(d_I) << " m; dt = " << dt << " s\n";

      // --- the intruder window: spring samples and CG frames at the intruder.
      std::vector<double>     P1s, T1s;
      const double            t_window0 = sys.time();
      {
        const std::size_t n_frames  = std::size_t(std::round(c.intruder_time / c.averaging_interval));
        const std::size_t per_frame = std::max<std::size_t>(
          1, std::size_t(std::round(c.averaging_interval / c.sampling_interval)));
        Progress progress("dem_intruder_chute intruder window", double(n_frames), ctx.is_root());
        for (std::size_t k = 0; k < n_frames; ++k)
          {
            for (std::size_t m = 0; m < per_frame; ++m)
              {
                sys.run(steps_for(c.averaging_interval / double(per_frame)));
                extension.push_back(sample_spring(4));
              }
            check_lost("intruder window");
            record_flow(4);
            const Eigen::Vector3d   at = p.x[intruder];
            const cg::Snapshot      snap = calibration::dem_snapshot(sys);
            const cg::CoarseGrainer cP(heaviside(w_P), cg::EvaluationSet::at_points({at}));
            const cg::CoarseGrainer cT(heaviside(w_T), cg::EvaluationSet::at_points({at}));
            const double            P = cP.evaluate(snap).front().pressure();
            const double            T = cT.evaluate(snap).front().temperature;
            P1s.push_back(P);
            T1s.push_back(T);
            frames.add_row({sys.time(), sys.time() / tau, 4, P, T, at.x(), at.y(), at.z()});
            progress.update(double(k + 1), "height " + fmt((at.z() - z0) / d, 3) + " d, P_1 = " + fmt(P) + " Pa");
          }
        progress.finish();
      }
      snapshot();

      // --- figures: the spring's mean force and its batch-means error.
      const unsigned                B   = c.sub_windows;
      const calibration::BatchMeans ext = window_mean(extension, B);
      const double F_spring = -k_s * ext.mean, F_spring_se = k_s * ext.standard_error;
      const double F_lift   = -F_spring + weight; // −(F_s + F_g), F_g = −m_I g_y
      const double lift_norm = F_lift / weight, lift_norm_se = F_spring_se / weight;
      const calibration::BatchMeans P0 = window_mean(P0s, B), T0 = window_mean(T0s, B);
      const calibration::BatchMeans P1 = window_mean(P1s, B), T1 = window_mean(T1s, B);
      const segregation::ThermalPerturbation pert =
        segregation::thermal_perturbation({P0.mean, T0.mean}, {P1.mean, T1.mean});
      // Errors of the ratios, the two windows independent.
      const double dP_se = std::hypot(P1.standard_error / P0.mean, P1.mean * P0.standard_error / (P0.mean * P0.mean));
      const double dT_se = std::hypot(T1.standard_error / T0.mean, T1.mean * T0.standard_error / (T0.mean * T0.mean));
      auto         mean_of = [](const std::vector<double> &x) {
        double m = 0;
        for (const double v : x)
          m += v / double(x.size());
        return m;
      };
      const double phi = mean_of(phis), rate = mean_of(rates), mu = mean_of(mus), P_prof = mean_of(Ps_profile);
      segregation::Bed bed;
      bed.solid_fraction    = phi;
      bed.particle_density  = rho_p;
      bed.particle_diameter = d;
      bed.gravity           = g_y;
      const segregation::Intruder sphere{d_I, rho_I};
      const double model = segregation::normalised_thermal_lift(pert, c.density_ratio);
      const double jing  = segregation::jing_lift(bed, sphere) / weight;
      const double classic = segregation::classic_archimedean_buoyancy(bed, sphere) / weight;
      const auto   neutral = segregation::neutral_density_ratio(pert);
      const segregation::ShearState flow{segregation::inertial_number(bed, rate, P_prof), mu, rate};

      io::Json &s = ctx.summary();
      if (c.size_ratio >= 1.0)
        {
          const double phi_I = segregation::intruder_solid_fraction(bed, sphere,
                                                                    segregation::SolidFractionFit::sheared());
          s["intruder_solid_fraction_fit"] = phi_I;
          s["lift_normalised_van_der_vaart"] =
            segregation::van_der_vaart_lift(bed, sphere, flow, phi_I) / weight;
          s["lift_normalised_van_der_vaart_thesis_fit"] =
            segregation::van_der_vaart_lift(bed, sphere, flow, phi_I, segregation::SaffmanFit::thesis()) / weight;
        }
      s["n_spheres"]                     = double(chute.n_mobile);
      s["n_base_spheres"]                = double(chute.base.count);
      s["inclination_deg"]               = c.geometry.inclination;
      s["size_ratio"]                    = c.size_ratio;
      s["density_ratio"]                 = c.density_ratio;
      s["spring_stiffness_N_per_m"]      = k_s;
      s["anchor_height_d"]               = c.height;
      s["time_step_s"]                   = dt;
      s["time_unit_s"]                   = tau;
      s["steady_detected_tau"]           = t_steady / tau;
      s["mean_velocity_m_per_s"]         = su.mean;
      s["intruder_window_tau"]           = (sys.time() - t_window0) / tau;
      s["spring_samples"]                = double(extension.size());
      s["sub_windows"]                   = double(B);
      s["extension_mean_d"]              = ext.mean / d;
      s["extension_standard_error_d"]    = ext.standard_error / d;
      s["spring_force_N"]                = F_spring;
      s["spring_force_standard_error_N"] = F_spring_se;
      s["spring_force_batch_lag1"]       = ext.lag1_correlation;
      s["intruder_weight_N"]             = weight;
      s["lift_force_N"]                  = F_lift;
      s["lift_normalised"]               = lift_norm;
      s["lift_normalised_standard_error"] = lift_norm_se;
      s["lift_over_rho_p_g_V"]           = F_lift / (rho_p * g_y * V_I);
      s["intruder_rises"]                = lift_norm > 1.0 ? 1.0 : 0.0;
      s["cg_radius_stress_d"]            = w_P / d;
      s["cg_radius_temperature_d"]       = w_T / d;
      s["pressure_reference_Pa"]         = P0.mean;
      s["pressure_reference_standard_error_Pa"] = P0.standard_error;
      s["pressure_overburden_Pa"]        = mean_of(overburden);
      s["temperature_reference_J"]       = T0.mean;
      s["pressure_intruder_Pa"]          = P1.mean;
      s["temperature_intruder_J"]        = T1.mean;
      s["pressure_change_relative"]      = pert.pressure_change;
      s["pressure_change_standard_error"] = dP_se;
      s["temperature_change_relative"]   = pert.temperature_change;
      s["temperature_change_standard_error"] = dT_se;
      s["lift_normalised_model"]         = model;
      s["lift_normalised_jing"]          = jing;
      s["lift_normalised_classic_archimedes"] = classic;
      s["neutral_density_ratio_model"]   = neutral ? *neutral : 0.0;
      s["solid_fraction_at_anchor"]      = phi;
      s["shear_rate_at_anchor_per_s"]    = rate;
      s["friction_at_anchor"]            = mu;
      s["inertial_number_at_anchor"]     = flow.inertial_number;
      s["snapshots"]                     = double(n_snapshots);

      if (ctx.is_root())
        {
          series.write_csv(ctx.path("dem-intruder-chute-series.csv"));
          spring.write_csv(ctx.path("dem-intruder-chute-spring.csv"));
          frames.write_csv(ctx.path("dem-intruder-chute-cg.csv"));
          std::vector<double> t_sp, f_sp, t_line, mean_line, model_line;
          const auto          tcol = spring.column("time_tau"), fcol = spring.column("spring_force_N");
          for (std::size_t k = 0; k < tcol.size(); ++k)
            {
              t_sp.push_back(tcol[k]);
              f_sp.push_back(fcol[k] / weight);
            }
          t_line     = {t_window0 / tau, sys.time() / tau};
          mean_line  = {F_spring / weight, F_spring / weight};
          // The model's net force on the spring: F_s = m_I g_y (1 − model).
          model_line = {1.0 - model, 1.0 - model};
          io::Plot plot("Intruder d_I/d_p = " + fmt(c.size_ratio, 3) + ", rho_I/rho_p = " + fmt(c.density_ratio, 3) +
                          ", k = " + fmt(k_s, 3) + " N/m",
                        "t / sqrt(d/g)", "spring force / (m_I g cos theta)");
          plot.add({"spring force -k (y - y_0)", t_sp, f_sp, "-"})
            .add({"window mean " + fmt(F_spring / weight, 3) + " +- " + fmt(lift_norm_se, 2), t_line, mean_line, "--"})
            .add({"model Eq. 5.33: 1 - F_lift/(m_I g_y)", t_line, model_line, ":"});
          plot.write_png(ctx.path("dem-intruder-chute-spring.png"));
        }
      s["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
      ctx.log() << "  spring force " << fmt(F_spring) << " +- " << fmt(F_spring_se, 2) << " N; F_lift/(m_I g_y) = "
                << fmt(lift_norm) << " +- " << fmt(lift_norm_se, 2) << " (" << (lift_norm > 1 ? "rises" : "sinks")
                << ")\n  dP/P_0 = " << fmt(pert.pressure_change) << " +- " << fmt(dP_se, 2)
                << ", dT/T_0 = " << fmt(pert.temperature_change) << " +- " << fmt(dT_se, 2)
                << "; model (Eq. 5.33) " << fmt(model) << ", Jing " << fmt(jing) << ", phi rho_p/rho_I "
                << fmt(classic) << "\n";
    }
  } // namespace

  std::unique_ptr<Scene> make_dem_intruder_chute_scene() { return std::make_unique<DemIntruderChuteScene>(); }
} // namespace granular
