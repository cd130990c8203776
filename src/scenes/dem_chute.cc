// Scene `dem_chute`: DEM flow of frictional spheres down a rough incline
// (thesis ch. 2, Fig. 2.2–2.3; Silbert et al. 2001), periodic in x (flow)
// and y, over a rough base of glued spheres, gravity tilted by θ. The layer
// runs until the shared steady-state detector (calibration/steady_state.h)
// accepts its mean velocity and kinetic energy, then the Gaussian z-profiles
// of φ, u_x and σ are time-averaged. From them: the bulk solid fraction, the
// free surface, a fit of the Bagnold shape u = u_0 + A [1 − (1 − z/h)^{3/2}]
// (Levenberg–Marquardt of the calibration module) with its residual, the
// local μ(I), and the continuum μ(I) chute (continuum::BagnoldProfile, the
// exact solution the chute_flow scene reproduces) with the constants of the
// included calibration.prm (docs/theory/dem.md §11).
#include <granular/analysis/linear_fit.h>
#include <granular/calibration/bagnold_fit.h>
#include <granular/calibration/dem_snapshot.h>
#include <granular/calibration/steady_state.h>
#include <granular/cg/coarse_grainer.h>
#include <granular/cg/output.h>
#include <granular/cg/time_average.h>
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/dem/chute.h>
#include <granular/dem/layering.h>
#include <granular/dem/parameters.h>
#include <granular/dem/rough_base.h>
#include <granular/dem/snapshot_writers.h>
#include <granular/dem/system.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>
#include <granular/io/pvd.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/rheology_factory.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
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

    /// dem_chute's defaults of the shared geometry entries (dem/chute.h).
    const dem::ChuteGeometry chute_defaults{10, 10, 16, 24};

    struct ChuteSettings
    {
      dem::ChuteGeometry geometry = chute_defaults;
      double output_interval = 1, minimum_time = 60, maximum_time = 1500, check_interval = 10; // in sqrt(d/g)
      double averaging_time = 50, averaging_interval = 0.5;     // in sqrt(d/g)
      double snapshot_interval = 100;                            // in sqrt(d/g); 0: none
      double cg_width = 0.5, bulk_margin = 3, fit_margin = 1;   // in d
      unsigned seed = 1;
    };

    class DemChuteScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      ChuteSettings                c;
      dem::DemParameters           dem_prm;
      rheology::MuOfIParameters    law;
      std::optional<rheology::LinearDilatancy> dilatancy;
    };

    void DemChuteScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection("DEM chute");
      dem::declare_chute_geometry(prm, chute_defaults);
      prm.declare_entry("Output interval", "1", Patterns::Double(1e-3, 1e3),
                        "[sqrt(d/g)] Time between two points of the mean-velocity and kinetic-energy "
                        "series that the steady-state detector reads.");
      prm.declare_entry("Minimum time", "60", Patterns::Double(0, 1e6),
                        "[sqrt(d/g)] Time run before steady state is tested.");
      prm.declare_entry("Maximum time", "1500", Patterns::Double(1, 1e7),
                        "[sqrt(d/g)] Time limit: not steady by then is a numerical failure (exit 3) "
                        "with the detector's diagnostics.");
      prm.declare_entry("Check interval", "10", Patterns::Double(1e-3, 1e6),
                        "[sqrt(d/g)] Time between two steady-state tests.");
      prm.declare_entry("Averaging time", "50", Patterns::Double(1e-3, 1e6),
                        "[sqrt(d/g)] Time over which the CG profiles are averaged once steady.");
      prm.declare_entry("Averaging interval", "0.5", Patterns::Double(1e-4, 1e3),
                        "[sqrt(d/g)] Time between two CG frames of the average.");
      prm.declare_entry("Snapshot interval", "100", Patterns::Double(0, 1e6),
                        "[sqrt(d/g)] Time between two VTU particle snapshots (0: only the first "
                        "and the last).");
      prm.declare_entry("CG width", "0.5", Patterns::Double(0.05, 5),
                        "[d] Standard deviation w of the Gaussian kernel of the z-profiles.");
      prm.declare_entry("Bulk margin", "3", Patterns::Double(0, 50),
                        "[d] Distance from the base and from the free surface excluded from the "
                        "bulk averages (phi, mu, hydrostatic check).");
      prm.declare_entry("Fit margin", "1", Patterns::Double(0, 50),
                        "[d] Distance from the base and from the free surface excluded from the "
                        "Bagnold fit of u_x(z).");
      prm.declare_entry("Seed", "1", Patterns::Integer(0, 1 << 30), "[-] Random seed.");
      prm.leave_subsection();
      dem::DemParameters::declare_parameters(prm);
      // Only the mu(I) and Dilatancy constants are read: the continuum chute
      // to compare with. `include` a calibration.prm to set them.
      rheology::declare_rheology_parameters(prm);
    }

    void DemChuteScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("DEM chute");
      c.geometry               = dem::parse_chute_geometry(prm, "DEM chute");
      c.output_interval        = prm.get_double("Output interval");
      c.minimum_time           = prm.get_double("Minimum time");
      c.maximum_time           = prm.get_double("Maximum time");
      c.check_interval         = prm.get_double("Check interval");
      c.averaging_time         = prm.get_double("Averaging time");
      c.averaging_interval     = prm.get_double("Averaging interval");
      c.snapshot_interval      = prm.get_double("Snapshot interval");
      c.cg_width               = prm.get_double("CG width");
      c.bulk_margin            = prm.get_double("Bulk margin");
      c.fit_margin             = prm.get_double("Fit margin");
      c.seed                   = unsigned(prm.get_integer("Seed"));
      prm.leave_subsection();
      dem_prm.parse_parameters(prm);
      law = rheology::parse_mu_of_i_parameters(prm);
      dilatancy.emplace(rheology::create_dilatancy_law(prm));

      if (!(c.maximum_time > c.minimum_time))
        throw InputError("DEM chute/Maximum time (" + std::to_string(c.maximum_time) +
                         ") must exceed Minimum time (" + std::to_string(c.minimum_time) + ")");
      if ((c.maximum_time - 0.5 * c.minimum_time) / c.output_interval < 80)
        throw InputError("DEM chute/Output interval: the steady-state test needs at least 2 x 20 "
                         "batches in the second half of the series: Maximum time / Output "
                         "interval must exceed 80");
      if (dem_prm.settings.dimension != 3)
        throw InputError("DEM/Dimension: dem_chute is a 3D scene (got " +
                         std::to_string(dem_prm.settings.dimension) + ")");
      if (dem_prm.species.size() != 1)
        throw InputError("DEM/Number of species: dem_chute takes one species (the base is made of it)");
      const double d = dem_prm.sizes[0].diameter;
      // The continuum I = γ̇ d / sqrt(P/ρ_p) must be formed with the same grains.
      if (std::abs(law.grain_diameter / d - 1.0) > 0.01 ||
          std::abs(law.grain_density / dem_prm.species[0].density - 1.0) > 0.01)
        throw InputError("Rheology/mu(I)/Grain diameter and Grain density (" +
                         std::to_string(law.grain_diameter) + " m, " + std::to_string(law.grain_density) +
                         " kg/m^3) must match DEM/Species 1/Diameter and Density (" + std::to_string(d) +
                         " m, " + std::to_string(dem_prm.species[0].density) +
                         " kg/m^3) within 1 %: include the calibration.prm made for these grains");
      // Checked here, not by the continuum profile after the whole DEM run.
      if (!(c.geometry.inclination > 0.0))
        throw InputError("DEM chute/Inclination = " + std::to_string(c.geometry.inclination) +
                         " deg: must be > 0 (a flat chute does not flow; allowed (0, 60] deg)");
      if (!(dem_prm.settings.gravity.norm() > 0.0))
        throw InputError("DEM/Gravity: dem_chute needs gravity (its magnitude is tilted by the "
                         "Inclination)");
      if (2.0 * c.bulk_margin + 1.0 > c.geometry.depth)
        throw InputError("DEM chute/Bulk margin: 2 x margin + 1 d must fit in the Depth (" +
                         std::to_string(c.geometry.depth) + " d)");
    }

    std::string fmt(double x, int precision = 4)
    {
      std::ostringstream s;
      s << std::setprecision(precision) << x;
      return s.str();
    }

    /// Height where φ, coming down from above, first reaches `level` (linear
    /// interpolation); the top of the profile if it never does.
    double crossing_from_above(const std::vector<double> &z, const std::vector<double> &phi, double level)
    {
      for (std::size_t k = z.size() - 1; k > 0; --k)
        if (phi[k - 1] >= level && phi[k] < level)
          return z[k - 1] + (level - phi[k - 1]) / (phi[k] - phi[k - 1]) * (z[k] - z[k - 1]);
      return z.back();
    }

    void DemChuteScene::run(RunContext &ctx)
    {
      const auto   t_wall0 = std::chrono::steady_clock::now();
      const double d = dem_prm.sizes[0].diameter, rho_p = dem_prm.species[0].density;
      const double g = dem_prm.settings.gravity.norm(), theta = c.geometry.inclination * M_PI / 180.0;
      const double tau = std::sqrt(d / g); // time unit
      std::mt19937_64 rng(c.seed);

      // --- the chute (dem/chute.h): a touching square lattice of glued
      // spheres at random heights or spheres placed at random, a flat wall
      // under it, the spheres on a loose lattice above.
      dem::Chute chute = dem::build_chute(c.geometry, dem_prm.species, dem_prm.sizes[0], dem_prm.springs,
                                          dem_prm.model, dem_prm.settings, rng);
      dem::DemSystem                &sys        = chute.system;
      const dem::RoughBaseResult    &base_built = chute.base;
      const double                   z_base     = base_built.mean_top; // the floor level
      const std::size_t              n_base     = base_built.count, n_mobile = chute.n_mobile;
      const double dt = sys.time_step();
      ctx.log() << "dem_chute: " << n_mobile << " spheres over " << n_base << " glued base spheres ("
                << (c.geometry.base == dem::RoughBase::Kind::random ? "random, coverage " + fmt(base_built.coverage, 3)
                                                           : std::string("lattice"))
                << ", d_w = " << c.geometry.base_diameter << " d), theta = " << c.geometry.inclination << " deg, dt = " << dt
                << " s, sqrt(d/g) = " << tau << " s\n";

      const auto &p = sys.particles();
      auto        mean_state = [&](double &U, double &ke) {
        const dem::FlowState f = dem::mean_flow_state(p);
        U                      = f.mean_velocity;
        ke                     = f.kinetic_energy;
      };

      std::filesystem::create_directories(ctx.path("snapshots"));
      io::PvdCollection pvd(ctx.path("dem-chute.pvd"));
      int  n_snapshots = 0;
      auto snapshot    = [&] {
        if (!ctx.is_root())
          return;
        const std::string name = "snapshots/particles_" + std::to_string(n_snapshots++) + ".vtu";
        dem::write_vtu(ctx.path(name), p);
        pvd.add(sys.time(), name);
      };
      snapshot();

      // Layering of the flow (dem/layering.h) within Bulk margin of the base
      // and in the bulk above it (to the nominal Depth minus the margin),
      // layer spacings 0.6-1.2 d: an ordered flow over an ordered base shows
      // here while it fails to settle.
      const double mb_layers = c.bulk_margin * d;
      auto         layering_now = [&] {
        return std::array<dem::Layering, 2>{
          {dem::layering(p, 2, z_base, z_base + mb_layers, 0.6 * d, 1.2 * d, 121),
           dem::layering(p, 2, z_base + mb_layers, z_base + c.geometry.depth * d - mb_layers, 0.6 * d, 1.2 * d, 121)}};
      };
      auto layering_text = [&](const std::array<dem::Layering, 2> &l) {
        return "layering order " + fmt(l[0].order, 3) + " near the base, " + fmt(l[1].order, 3) +
               " in the bulk (spacing " + fmt(l[1].spacing / d, 3) + " d; 1 for spheres in planes)";
      };

      // --- run to steady state: U(t) and KE(t) every Output interval.
      const std::size_t steps_out = std::max<std::size_t>(1, std::size_t(std::round(c.output_interval * tau / dt)));
      io::Table series_table({"time_s", "time_tau", "mean_velocity_m_per_s", "kinetic_energy_J_per_kg",
                              "layering_base", "layering_bulk"});
      std::vector<double> ts, Us, kes;
      calibration::SteadyState su, sk;
      double next_snapshot = c.snapshot_interval;

      // SIGINT/SIGTERM (core/interrupt.h): the series so far, a last snapshot,
      // the DEM state (DemSystem::load_checkpoint reads it) and the figures
      // reached go out before the driver marks the summary "interrupted".
      std::string phase = "run to steady state";
      auto        write_interrupted = [&] {
        double U = 0, ke = 0;
        mean_state(U, ke);
        const auto lay = layering_now();
        io::Json  &s   = ctx.summary();
        s["interrupted_during"]          = phase;
        s["time_reached_tau"]            = sys.time() / tau;
        s["steps"]                       = double(sys.step_count());
        s["n_spheres"]                   = double(n_mobile);
        s["n_base_spheres"]              = double(n_base);
        s["base_coverage"]               = base_built.coverage;
        s["mean_velocity_last_m_per_s"]  = U;
        s["kinetic_energy_last_J_per_kg"] = ke;
        s["layering_order_base"]         = lay[0].order;
        s["layering_order_bulk"]         = lay[1].order;
        s["state_checkpoint"]            = "dem-chute-state.ckp";
        if (ctx.is_root())
          {
            series_table.write_csv(ctx.path("dem-chute-series.csv"));
            sys.save_checkpoint(ctx.path("dem-chute-state.ckp"), {{"time_tau", {sys.time() / tau}}});
          }
        snapshot();
        ctx.log() << "dem_chute: stopped at t = " << fmt(sys.time() / tau) << " sqrt(d/g), U = " << fmt(U)
                  << " m/s, " << layering_text(lay) << "; series, snapshot and dem-chute-state.ckp written\n";
      };
      try
        {
          Progress progress("dem_chute to steady state", c.maximum_time, ctx.is_root());
          const bool steady = calibration::run_until_steady(
            [&] {
              sys.run(steps_out);
              if (!sys.lost_particles().empty())
                throw NumericalFailure("dem_chute: particle " + std::to_string(sys.lost_particles().front()) +
                                       " left the box (the layer is not confined: inclination too steep?)");
              double U, ke;
              mean_state(U, ke);
              const double t   = sys.time() / tau;
              const auto   lay = layering_now();
              ts.push_back(sys.time());
              Us.push_back(U);
              kes.push_back(ke);
              series_table.add_row({sys.time(), t, U, ke, lay[0].order, lay[1].order});
              progress.update(t, "U = " + fmt(U) + " m/s, KE/m = " + fmt(ke) + " m^2/s^2");
              if (c.snapshot_interval > 0 && t >= next_snapshot)
                {
                  snapshot();
                  next_snapshot += c.snapshot_interval;
                }
              return t;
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
                series_table.write_csv(ctx.path("dem-chute-series.csv"));
              throw NumericalFailure("dem_chute: no steady state within the time limit (Maximum time = " +
                                     fmt(c.maximum_time) + " sqrt(d/g) = " + fmt(c.maximum_time * tau) +
                                     " s; an accelerating layer has none). Diagnostics:\n  mean velocity: " +
                                     su.diagnostics + "\n  kinetic energy: " + sk.diagnostics + "\n  " +
                                     layering_text(layering_now()) +
                                     ": a bulk order that grows over the series (dem-chute-series.csv, "
                                     "layering_bulk) means the flow is ordering into layers that slide on "
                                     "one another, which an ordered base favours (DEM chute/Base = random)");
            }
          progress.finish("steady: U = " + fmt(su.mean) + " +- " + fmt(su.standard_error, 2) + " m/s");
        }
      catch (const Interrupted &)
        {
          write_interrupted();
          throw;
        }
      const double t_steady = std::max(su.start_time, sk.start_time);
      const double t_detect = sys.time();
      ctx.log() << "  steady from t = " << fmt(t_steady / tau) << " sqrt(d/g) (detected at "
                << fmt(t_detect / tau) << "): U = " << fmt(su.mean) << " +- " << fmt(su.standard_error, 2)
                << " m/s\n";

      // --- time-averaged CG z-profiles over the averaging window.
      double z_top = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.moving(i))
          z_top = std::max(z_top, p.x[i].z());
      const double z_lo = z_base - 0.5 * d, z_hi = z_top + 3.0 * d;
      cg::CoarseGrainingOptions o;
      o.kernel            = cg::KernelType::gaussian;
      o.width             = c.cg_width * d;
      o.velocity_gradient = true;
      const int n_points  = 1 + int(std::ceil((z_hi - z_lo) / (0.25 * d)));
      const cg::CoarseGrainer grainer(o, cg::EvaluationSet::profile(2, z_lo, z_hi, n_points));
      cg::TimeAverage         avg(std::size_t(n_points), 3, true);
      std::vector<double>     t_avg, U_avg; // mean velocity over the averaging window
      const std::size_t steps_avg = std::max<std::size_t>(1, std::size_t(std::round(c.averaging_interval * tau / dt)));
      const std::size_t n_frames  = std::max<std::size_t>(2, std::size_t(std::round(c.averaging_time / c.averaging_interval)));
      std::vector<double>     layering_base_avg, layering_bulk_avg;
      phase = "averaging";
      try
        {
          Progress progress("dem_chute averaging", double(n_frames), ctx.is_root());
          for (std::size_t k = 0; k < n_frames; ++k)
            {
              sys.run(steps_avg);
              if (!sys.lost_particles().empty())
                throw NumericalFailure("dem_chute: particle " + std::to_string(sys.lost_particles().front()) +
                                       " left the box while averaging");
              avg.add(grainer.evaluate(calibration::dem_snapshot(sys)), sys.time());
              double U, ke;
              mean_state(U, ke);
              const auto lay = layering_now();
              series_table.add_row({sys.time(), sys.time() / tau, U, ke, lay[0].order, lay[1].order});
              t_avg.push_back(sys.time());
              U_avg.push_back(U);
              layering_base_avg.push_back(lay[0].order);
              layering_bulk_avg.push_back(lay[1].order);
              progress.update(double(k + 1), "U = " + fmt(U) + " m/s");
            }
          progress.finish();
        }
      catch (const Interrupted &)
        {
          write_interrupted();
          throw;
        }
      snapshot();

      // Residual acceleration over the averaging window, two ways: the
      // least-squares slope of U(t), and the momentum balance of the profiles,
      // dU/dt = g cosθ (tanθ − τ/σ_zz) (zero in steady uniform flow).
      const double acceleration = analysis::fit_line(t_avg, U_avg).slope;

      // --- analysis of the averaged profiles
      const auto  &pts = grainer.evaluation_set().points;
      std::vector<double> z(pts.size()), phi(pts.size()), ux(pts.size()), szz(pts.size()), tau_xz(pts.size()),
        P(pts.size()), dudz(pts.size());
      const std::size_t c_phi = avg.column("phi"), c_u = avg.column("ux_m_per_s"), c_szz = avg.column("szz_Pa"),
                        c_sxz = avg.column("sxz_Pa"), c_P = avg.column("P_Pa"),
                        c_g = avg.column("dux_dz_per_s");
      for (std::size_t k = 0; k < pts.size(); ++k)
        {
          z[k]      = pts[k].z();
          phi[k]    = avg.mean(k, c_phi);
          ux[k]     = avg.mean(k, c_u);
          szz[k]    = avg.mean(k, c_szz);
          // Compressive-positive σ, first index the force: the x-momentum balance
          // is ∂_z σ_xz = ρ g sinθ, so τ = −σ_xz (not the symmetric part).
          tau_xz[k] = -avg.mean(k, c_sxz);
          P[k]      = avg.mean(k, c_P);
          dudz[k]   = avg.mean(k, c_g);
        }
      // Bulk φ and free surface h (φ = φ_b/2), iterated from a mass-based guess.
      double h = z_base + c.geometry.depth * d, phi_b = c.geometry.initial_solid_fraction;
      const double mb = c.bulk_margin * d;
      auto in_bulk = [&](double zz) { return zz >= z_base + mb && zz <= h - mb; };
      for (int it = 0; it < 4; ++it)
        {
          double s = 0;
          int    n = 0;
          for (std::size_t k = 0; k < z.size(); ++k)
            if (in_bulk(z[k]))
              {
                s += phi[k];
                ++n;
              }
          if (n == 0)
            throw NumericalFailure("dem_chute: no profile point in the bulk (flow depth " +
                                   fmt((h - z_base) / d) + " d, Bulk margin " + fmt(c.bulk_margin) + " d)");
          phi_b = s / n;
          h     = crossing_from_above(z, phi, 0.5 * phi_b);
        }
      const double H = h - z_base;

      // Bulk friction τ/σ_zz (= tan θ in steady uniform flow), local μ and I
      // with P = tr σ/3 as in the shear-cell calibration, hydrostatic check.
      double mu_zz = 0, mu_P = 0, I_loc = 0, mu_res = 0, hydro_err = 0;
      int    nb = 0;
      for (std::size_t k = 0; k < z.size(); ++k)
        if (in_bulk(z[k]))
          {
            const double I = std::abs(dudz[k]) * d / std::sqrt(P[k] / rho_p);
            mu_zz += tau_xz[k] / szz[k];
            mu_P += tau_xz[k] / P[k];
            I_loc += I;
            mu_res += tau_xz[k] / P[k] - law.friction(I);
            const double hydro = rho_p * phi_b * g * std::cos(theta) * (h - z[k]);
            hydro_err          = std::max(hydro_err, std::abs(szz[k] - hydro) / hydro);
            ++nb;
          }
      mu_zz /= nb;
      mu_P /= nb;
      I_loc /= nb;
      mu_res /= nb;

      // Bagnold fit u = u_0 + A [1 − (1 − ζ)^{3/2}], ζ = (z − z_base)/H, over
      // [z_base + fit margin, h − fit margin] (calibration/bagnold_fit.h).
      const calibration::BagnoldFit fit =
        calibration::fit_bagnold_profile(z, ux, z_base, H, z_base + c.fit_margin * d, h - c.fit_margin * d);
      if (fit.n_points < 4)
        throw NumericalFailure("dem_chute: fewer than 4 profile points for the Bagnold fit");
      if (!fit.converged)
        throw NumericalFailure("dem_chute: the Bagnold fit did not converge (" + fit.reason + ")");
      const double u0 = fit.slip, amp = fit.amplitude, u_surface = fit.surface_velocity;
      const double res_max = fit.residual_max, res_rms = fit.residual_rms;
      auto shape = [&](double zz) { return calibration::bagnold_shape(zz, z_base, H); };
      const double I_fit = calibration::bagnold_inertial_number(amp, d, phi_b, g, theta, H);

      // The continuum μ(I) chute with the calibrated constants, same H and φ_b.
      // The inputs are checked before the run; what the flow measured can
      // still give no layer (no grains left, φ outside (0, 1)).
      const auto continuum = [&] {
        try
          {
            return continuum::BagnoldProfile(law, continuum::ChuteGeometry{H, theta, phi_b, g});
          }
        catch (const InputError &e)
          {
            throw NumericalFailure("dem_chute: the measured flow (depth H = " + fmt(H) + " m, bulk phi = " +
                                   fmt(phi_b) + ") gives no continuum Bagnold profile: " + e.what());
          }
      }();
      const double u_cont_surface = continuum.surface_velocity();

      // --- outputs
      io::Table profile({"z_m", "z_above_base_d", "phi", "ux_m_per_s", "ux_bagnold_fit_m_per_s",
                         "ux_continuum_m_per_s", "szz_Pa", "szz_hydrostatic_Pa", "tau_Pa", "P_Pa",
                         "dux_dz_per_s", "inertial_number", "friction_tau_over_P"});
      // Plotted DEM points: where there are grains (φ > 0.01); above the surface
      // the averaged u mixes frames with and without a particle in reach.
      std::vector<double> zd, u_fit_curve, u_cont_curve, hydro_curve, zd_dem, ux_dem, phi_dem, szz_dem, tau_dem;
      for (std::size_t k = 0; k < z.size(); ++k)
        {
          const double zeta  = z[k] - z_base;
          const double inside = zeta >= 0 && zeta <= H;
          const double ufit  = inside ? u0 + amp * shape(z[k]) : 0.0;
          const double ucont = inside ? continuum.velocity(zeta) : 0.0;
          const double hyd   = z[k] <= h ? rho_p * phi_b * g * std::cos(theta) * (h - z[k]) : 0.0;
          const double I     = P[k] > 0 ? std::abs(dudz[k]) * d / std::sqrt(P[k] / rho_p) : 0.0;
          profile.add_row({z[k], zeta / d, phi[k], ux[k], ufit, ucont, szz[k], hyd, tau_xz[k], P[k], dudz[k], I,
                           P[k] > 0 ? tau_xz[k] / P[k] : 0.0});
          if (phi[k] > 0.01)
            {
              zd_dem.push_back(zeta / d);
              ux_dem.push_back(ux[k]);
              phi_dem.push_back(phi[k]);
              szz_dem.push_back(szz[k]);
              tau_dem.push_back(tau_xz[k]);
            }
          if (inside)
            {
              zd.push_back(zeta / d);
              u_fit_curve.push_back(ufit);
              u_cont_curve.push_back(ucont);
              hydro_curve.push_back(hyd);
            }
        }
      if (ctx.is_root())
        {
          profile.write_csv(ctx.path("dem-chute-profile.csv"));
          cg::write_fields(ctx.path("dem-chute-cg.csv"), grainer, avg);
          series_table.write_csv(ctx.path("dem-chute-series.csv"));
          io::Plot pu("DEM chute, theta = " + fmt(c.geometry.inclination, 3) + " deg: velocity", "u_x [m/s]",
                      "(z - z_base) / d");
          pu.add({"DEM (CG, w = " + fmt(c.cg_width, 2) + " d)", ux_dem, zd_dem, "o"})
            .add({"Bagnold fit u_0 + A[1-(1-z/h)^1.5]", u_fit_curve, zd, "-"})
            .add({"continuum mu(I) (calibration.prm), I = " + fmt(continuum.inertial_number(), 3),
                  u_cont_curve, zd, "--"});
          pu.write_png(ctx.path("dem-chute-velocity.png"));
          const std::vector<double> phi_line(zd.size(), phi_b),
            phi_I(zd.size(), dilatancy->solid_fraction(continuum.inertial_number()));
          io::Plot pp("DEM chute: solid fraction", "phi", "(z - z_base) / d");
          pp.add({"DEM (CG)", phi_dem, zd_dem, "o"})
            .add({"bulk phi = " + fmt(phi_b, 3), phi_line, zd, "-"})
            .add({"continuum phi(I) (calibration.prm)", phi_I, zd, "--"});
          pp.write_png(ctx.path("dem-chute-phi.png"));
          io::Plot ps("DEM chute: stress", "stress [Pa]", "(z - z_base) / d");
          ps.add({"sigma_zz (CG)", szz_dem, zd_dem, "o"})
            .add({"tau = -sigma_xz (CG)", tau_dem, zd_dem, "s"})
            .add({"rho_p phi g cos(theta) (h - z)", hydro_curve, zd, "-"});
          ps.write_png(ctx.path("dem-chute-stress.png"));
        }

      io::Json &s = ctx.summary();
      s["n_spheres"]                  = double(n_mobile);
      s["n_base_spheres"]             = double(n_base);
      s["inclination_deg"]            = c.geometry.inclination;
      s["tan_inclination"]            = std::tan(theta);
      s["time_step_s"]                = dt;
      s["time_unit_s"]                = tau;
      s["steady_start_tau"]           = t_steady / tau;
      s["steady_detected_tau"]        = t_detect / tau;
      s["mean_velocity_m_per_s"]      = su.mean;
      s["mean_velocity_standard_error"] = su.standard_error;
      s["averaging_frames"]           = double(avg.n_samples());
      s["averaging_time_tau"]         = (avg.last_time() - avg.first_time()) / tau;
      s["cg_width_d"]                 = c.cg_width;
      s["base_height_m"]              = z_base;
      s["surface_height_m"]           = h;
      s["flow_depth_d"]               = H / d;
      s["solid_fraction_bulk"]        = phi_b;
      s["solid_fraction_thesis"]      = 0.55; // thesis Fig. 3.3 caption and Fig. 5.5b (LIGGGHTS, same set-up)
      s["friction_tau_over_szz"]      = mu_zz;
      s["acceleration_fit_m_per_s2"]  = acceleration;
      s["acceleration_momentum_balance_m_per_s2"] = g * std::cos(theta) * (std::tan(theta) - mu_zz);
      s["friction_tau_over_P"]        = mu_P;
      s["inertial_number_local_bulk"] = I_loc;
      s["mu_of_I_residual_bulk"]      = mu_res;
      s["hydrostatic_error_max_relative"] = hydro_err;
      s["bagnold_slip_m_per_s"]       = u0;
      s["bagnold_amplitude_m_per_s"]  = amp;
      s["surface_velocity_dem_m_per_s"] = u_surface;
      s["surface_velocity_over_sqrt_gd"] = u_surface / std::sqrt(g * d);
      s["bagnold_residual_rms_relative"] = res_rms / u_surface;
      s["bagnold_residual_max_relative"] = res_max / u_surface;
      s["inertial_number_bagnold_fit"] = I_fit;
      s["continuum_mu_s"]             = law.mu_s;
      s["continuum_mu_2"]             = law.mu_2;
      s["continuum_I_0"]              = law.I_0;
      s["continuum_flowing"]          = continuum.flowing();
      s["inertial_number_continuum"]  = continuum.inertial_number();
      s["surface_velocity_continuum_m_per_s"] = u_cont_surface;
      s["velocity_ratio_dem_to_continuum"] = u_cont_surface > 0 ? u_surface / u_cont_surface : 0.0;
      s["solid_fraction_continuum"]   = dilatancy->solid_fraction(continuum.inertial_number());
      s["snapshots"]                  = double(n_snapshots);
      s["base"]                       = c.geometry.base == dem::RoughBase::Kind::random ? "random" : "lattice";
      s["base_coverage"]              = base_built.coverage;
      auto mean_of = [](const std::vector<double> &x) {
        double m = 0;
        for (const double v : x)
          m += v / double(x.size());
        return m;
      };
      // Over the averaging window (dem/layering.h; docs/theory/dem.md §11).
      s["layering_order_base"]        = mean_of(layering_base_avg);
      s["layering_order_bulk"]        = mean_of(layering_bulk_avg);
      s["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();

      ctx.log() << "  flow depth " << fmt(H / d) << " d, bulk phi = " << fmt(phi_b) << ", tau/szz = " << fmt(mu_zz)
                << " (tan theta = " << fmt(std::tan(theta)) << "), hydrostatic within " << fmt(100 * hydro_err, 2)
                << " %\n  Bagnold fit: u_0 = " << fmt(u0) << " m/s, A = " << fmt(amp) << " m/s, rms residual "
                << fmt(100 * res_rms / u_surface, 2) << " % of u_s, I = " << fmt(I_fit) << "\n  continuum mu(I): I = "
                << fmt(continuum.inertial_number()) << ", u_s = " << fmt(u_cont_surface) << " m/s (DEM "
                << fmt(u_surface) << " m/s); local DEM I = " << fmt(I_loc) << ", mu - mu_cal(I) = " << fmt(mu_res)
                << "\n  layering order " << fmt(mean_of(layering_base_avg), 3) << " near the base, "
                << fmt(mean_of(layering_bulk_avg), 3) << " in the bulk\n";
    }
  } // namespace

  std::unique_ptr<Scene> make_dem_chute_scene() { return std::make_unique<DemChuteScene>(); }
} // namespace granular
