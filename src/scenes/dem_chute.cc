// Scene `dem_chute`: DEM flow of frictional spheres down a rough incline
// (thesis ch. 2, Fig. 2.2–2.3; Silbert et al. 2001), periodic in x (flow)
// and y, over a rough base of glued spheres, gravity tilted by θ. The layer
// runs until the shared steady-state detector (calibration/steady_state.h)
// accepts its mean velocity and kinetic energy, then the Gaussian z-profiles
// of φ, u_x and σ are time-averaged. From them (calibration/chute_profile.h):
// the bulk solid fraction, the free surface, the local μ(I), a fit of the
// Bagnold shape u = u_0 + A [1 − (1 − z/h)^{3/2}] (calibration/bagnold_fit.h)
// with its residual, and the continuum μ(I) chute (continuum::BagnoldProfile,
// the exact solution the chute_flow scene reproduces) with the constants of
// the included calibration.prm (docs/theory/dem.md §11).
#include <granular/analysis/linear_fit.h>
#include <granular/analysis/series_statistics.h>
#include <granular/calibration/bagnold_fit.h>
#include <granular/calibration/chute_profile.h>
#include <granular/calibration/dem_snapshot.h>
#include <granular/calibration/flow_series.h>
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

    struct DemChuteParameters
    {
      dem::ChuteGeometry geometry = chute_defaults;
      double output_interval = 1, minimum_time = 60, maximum_time = 1500, check_interval = 10; // in sqrt(d/g)
      double averaging_time = 50, averaging_interval = 0.5;     // in sqrt(d/g)
      double snapshot_interval = 100;                            // in sqrt(d/g); 0: none
      double cg_width = 0.5, bulk_margin = 3, fit_margin = 1;   // in d
      unsigned seed = 1;
    };

    /// The phases of run(), in order: setup, run_to_steady, average, analyse,
    /// write_outputs and write_summary; write_interrupted on a signal.
    class DemChuteScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      void setup(RunContext &ctx);
      void run_to_steady(RunContext &ctx);
      void average(RunContext &ctx);
      void analyse();
      void write_outputs(RunContext &ctx) const;
      void write_summary(RunContext &ctx) const;
      void write_interrupted(RunContext &ctx);

      void                         snapshot(RunContext &ctx);
      /// What a row of the series holds besides the time.
      struct SeriesRow
      {
        dem::FlowState               flow;
        std::array<dem::Layering, 2> layering;
      };
      SeriesRow                    record_series_row();
      std::array<dem::Layering, 2> layering_now() const;
      std::string                  layering_text(const std::array<dem::Layering, 2> &l) const;

      DemChuteParameters                c;
      dem::DemParameters           dem_prm;
      rheology::MuOfIParameters    law;
      std::optional<rheology::LinearDilatancy> dilatancy;

      // setup()
      std::chrono::steady_clock::time_point t_wall0;
      double                            d = 0, rho_p = 0, g = 0, theta = 0, tau = 0, dt = 0, z_base = 0;
      std::optional<dem::Chute>         chute;
      std::optional<io::PvdCollection>  pvd;
      int                               n_snapshots = 0;
      io::Table   series_table{{"time_s", "time_tau", "mean_velocity_m_per_s", "kinetic_energy_J_per_kg",
                                "layering_base", "layering_bulk"}};
      std::string phase = "run to steady state"; ///< for the interrupted summary

      // run_to_steady()
      calibration::FlowSeries  flow; ///< U(t), KE(t) and their steady states
      double                   t_steady = 0, t_detect = 0;

      // average(): the CG profiles and, per frame, U and the layering orders
      std::optional<cg::CoarseGrainer> grainer;
      std::optional<cg::TimeAverage>   avg;
      std::vector<double>              t_avg, U_avg, layering_base_avg, layering_bulk_avg;

      // analyse()
      calibration::ChuteProfile profile;
      calibration::ChuteSurface surface;
      calibration::ChuteBulk    bulk;
      calibration::BagnoldFit   fit;
      double                    H = 0, acceleration = 0, I_fit = 0;
      std::optional<continuum::BagnoldProfile> continuum_chute;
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

    void DemChuteScene::run(RunContext &ctx)
    {
      setup(ctx);
      // SIGINT/SIGTERM (core/interrupt.h): the series so far, a last snapshot,
      // the DEM state (DemSystem::load_checkpoint reads it) and the figures
      // reached go out before the driver marks the summary "interrupted".
      try
        {
          run_to_steady(ctx);
          phase = "averaging";
          average(ctx);
        }
      catch (const Interrupted &)
        {
          write_interrupted(ctx);
          throw;
        }
      snapshot(ctx);
      analyse();
      write_outputs(ctx);
      write_summary(ctx);
    }

    /// The chute (dem/chute.h): a touching square lattice of glued spheres at
    /// random heights or spheres placed at random, a flat wall under it, the
    /// spheres on a loose lattice above; the first snapshot.
    void DemChuteScene::setup(RunContext &ctx)
    {
      t_wall0 = std::chrono::steady_clock::now();
      d       = dem_prm.sizes[0].diameter;
      rho_p   = dem_prm.species[0].density;
      g       = dem_prm.settings.gravity.norm();
      theta   = c.geometry.inclination * M_PI / 180.0;
      tau     = std::sqrt(d / g); // time unit
      std::mt19937_64 rng(c.seed);
      chute.emplace(dem::build_chute(c.geometry, dem_prm.species, dem_prm.sizes[0], dem_prm.springs,
                                     dem_prm.model, dem_prm.settings, rng));
      const dem::RoughBaseResult &base = chute->base;
      z_base = base.mean_top; // the floor level
      dt     = chute->system.time_step();
      ctx.log() << "dem_chute: " << chute->n_mobile << " spheres over " << base.count << " glued base spheres ("
                << (c.geometry.base == dem::RoughBase::Kind::random ? "random, coverage " + fmt(base.coverage, 3)
                                                                    : std::string("lattice"))
                << ", d_w = " << c.geometry.base_diameter << " d), theta = " << c.geometry.inclination
                << " deg, dt = " << dt << " s, sqrt(d/g) = " << tau << " s\n";

      std::filesystem::create_directories(ctx.path("snapshots"));
      pvd.emplace(ctx.path("dem-chute.pvd"));
      snapshot(ctx);
    }

    void DemChuteScene::snapshot(RunContext &ctx)
    {
      if (!ctx.is_root())
        return;
      const std::string name = "snapshots/particles_" + std::to_string(n_snapshots++) + ".vtu";
      dem::write_vtu(ctx.path(name), chute->system.particles());
      pvd->add(chute->system.time(), name);
    }

    // Layering of the flow (dem/chute.h) within Bulk margin of the base and
    // in the bulk above it (to the nominal Depth minus the margin): an
    // ordered flow over an ordered base shows here while it fails to settle.
    std::array<dem::Layering, 2> DemChuteScene::layering_now() const
    {
      return dem::chute_layering(chute->system.particles(), z_base, c.bulk_margin * d,
                                 z_base + c.geometry.depth * d, d);
    }

    std::string DemChuteScene::layering_text(const std::array<dem::Layering, 2> &l) const
    {
      return "layering order " + fmt(l[0].order, 3) + " near the base, " + fmt(l[1].order, 3) +
             " in the bulk (spacing " + fmt(l[1].spacing / d, 3) + " d; 1 for spheres in planes)";
    }

    DemChuteScene::SeriesRow DemChuteScene::record_series_row()
    {
      const dem::DemSystem &sys = chute->system;
      const SeriesRow       row{dem::mean_flow_state(sys.particles()), layering_now()};
      series_table.add_row({sys.time(), sys.time() / tau, row.flow.mean_velocity, row.flow.kinetic_energy,
                            row.layering[0].order, row.layering[1].order});
      return row;
    }

    /// U(t) and KE(t) every Output interval until both are steady.
    void DemChuteScene::run_to_steady(RunContext &ctx)
    {
      dem::DemSystem     &sys       = chute->system;
      const std::size_t   steps_out = std::max<std::size_t>(1, std::size_t(std::round(c.output_interval * tau / dt)));
      double              next_snapshot = c.snapshot_interval;
      Progress            progress("dem_chute to steady state", c.maximum_time, ctx.is_root());
      const bool          steady = calibration::run_until_steady(
        [&] {
          sys.run(steps_out);
          if (!sys.lost_particles().empty())
            throw NumericalFailure("dem_chute: particle " + std::to_string(sys.lost_particles().front()) +
                                   " left the box (the layer is not confined: inclination too steep?)");
          const dem::FlowState f = record_series_row().flow;
          const double         t = sys.time() / tau;
          flow.add(sys.time(), f.mean_velocity, f.kinetic_energy);
          progress.update(t, "U = " + fmt(f.mean_velocity) + " m/s, KE/m = " + fmt(f.kinetic_energy) + " m^2/s^2");
          if (c.snapshot_interval > 0 && t >= next_snapshot)
            {
              snapshot(ctx);
              next_snapshot += c.snapshot_interval;
            }
          return t;
        },
        [&] { return flow.is_steady(); },
        {c.minimum_time, c.check_interval, c.maximum_time});
      if (!steady)
        {
          if (ctx.is_root())
            series_table.write_csv(ctx.path("dem-chute-series.csv"));
          throw NumericalFailure("dem_chute: no steady state within the time limit (Maximum time = " +
                                 fmt(c.maximum_time) + " sqrt(d/g) = " + fmt(c.maximum_time * tau) +
                                 " s; an accelerating layer has none). Diagnostics:\n  mean velocity: " +
                                 flow.velocity.diagnostics + "\n  kinetic energy: " + flow.energy.diagnostics + "\n  " +
                                 layering_text(layering_now()) +
                                 ": a bulk order that grows over the series (dem-chute-series.csv, "
                                 "layering_bulk) means the flow is ordering into layers that slide on "
                                 "one another, which an ordered base favours (DEM chute/Base = random)");
        }
      const calibration::SteadyState &su = flow.velocity;
      progress.finish("steady: U = " + fmt(su.mean) + " +- " + fmt(su.standard_error, 2) + " m/s");
      t_steady = flow.steady_start();
      t_detect = sys.time();
      ctx.log() << "  steady from t = " << fmt(t_steady / tau) << " sqrt(d/g) (detected at "
                << fmt(t_detect / tau) << "): U = " << fmt(su.mean) << " +- " << fmt(su.standard_error, 2)
                << " m/s\n";
    }

    /// Time-averaged CG z-profiles over the averaging window.
    void DemChuteScene::average(RunContext &ctx)
    {
      dem::DemSystem &sys = chute->system;
      grainer.emplace(calibration::chute_profile_grainer(sys.particles(), z_base, d, c.cg_width * d));
      avg.emplace(grainer->evaluation_set().points.size(), 3, true);
      const std::size_t steps_avg = std::max<std::size_t>(1, std::size_t(std::round(c.averaging_interval * tau / dt)));
      const std::size_t n_frames  = std::max<std::size_t>(2, std::size_t(std::round(c.averaging_time / c.averaging_interval)));
      Progress progress("dem_chute averaging", double(n_frames), ctx.is_root());
      for (std::size_t k = 0; k < n_frames; ++k)
        {
          sys.run(steps_avg);
          if (!sys.lost_particles().empty())
            throw NumericalFailure("dem_chute: particle " + std::to_string(sys.lost_particles().front()) +
                                   " left the box while averaging");
          avg->add(grainer->evaluate(calibration::dem_snapshot(sys)), sys.time());
          const SeriesRow row = record_series_row();
          const double    U   = row.flow.mean_velocity;
          t_avg.push_back(sys.time());
          U_avg.push_back(U);
          layering_base_avg.push_back(row.layering[0].order);
          layering_bulk_avg.push_back(row.layering[1].order);
          progress.update(double(k + 1), "U = " + fmt(U) + " m/s");
        }
      progress.finish();
    }

    /// The averaged profiles: bulk φ and free surface, bulk friction and I,
    /// the Bagnold fit, the continuum chute of the same depth and φ_b.
    void DemChuteScene::analyse()
    {
      // Residual acceleration over the averaging window, two ways: the
      // least-squares slope of U(t) here, and the momentum balance of the
      // profiles, dU/dt = g cosθ (tanθ − τ/σ_zz) (zero in steady uniform
      // flow), in the summary.
      acceleration = analysis::fit_line(t_avg, U_avg).slope;

      profile = calibration::chute_profile(*grainer, *avg);
      // h (φ = φ_b/2) iterated from a mass-based guess.
      surface = calibration::chute_free_surface(profile, z_base, c.bulk_margin * d, z_base + c.geometry.depth * d,
                                                c.geometry.initial_solid_fraction);
      if (!surface.found)
        throw NumericalFailure("dem_chute: no profile point in the bulk (flow depth " +
                               fmt((surface.height - z_base) / d) + " d, Bulk margin " + fmt(c.bulk_margin) + " d)");
      const double h = surface.height, phi_b = surface.solid_fraction;
      H              = h - z_base;
      // Local μ and I with P = tr σ/3 as in the shear-cell calibration.
      bulk = calibration::chute_bulk(profile, surface, z_base, c.bulk_margin * d, d, rho_p, g, theta, law);

      // Bagnold fit over [z_base + fit margin, h − fit margin].
      fit = calibration::fit_bagnold_profile(profile.z, profile.velocity, z_base, H, z_base + c.fit_margin * d,
                                             h - c.fit_margin * d);
      if (fit.n_points < 4)
        throw NumericalFailure("dem_chute: fewer than 4 profile points for the Bagnold fit");
      if (!fit.converged)
        throw NumericalFailure("dem_chute: the Bagnold fit did not converge (" + fit.reason + ")");
      I_fit = calibration::bagnold_inertial_number(fit.amplitude, d, phi_b, g, theta, H);

      // The continuum μ(I) chute with the calibrated constants. The inputs
      // are checked before the run; what the flow measured can still give
      // no layer (no grains left, φ outside (0, 1)).
      try
        {
          continuum_chute.emplace(law, continuum::ChuteGeometry{H, theta, phi_b, g});
        }
      catch (const InputError &e)
        {
          throw NumericalFailure("dem_chute: the measured flow (depth H = " + fmt(H) + " m, bulk phi = " +
                                 fmt(phi_b) + ") gives no continuum Bagnold profile: " + e.what());
        }
    }

    void DemChuteScene::write_outputs(RunContext &ctx) const
    {
      const calibration::ChuteProfile &p = profile;
      const double h = surface.height, phi_b = surface.solid_fraction;
      io::Table    table({"z_m", "z_above_base_d", "phi", "ux_m_per_s", "ux_bagnold_fit_m_per_s",
                          "ux_continuum_m_per_s", "szz_Pa", "szz_hydrostatic_Pa", "tau_Pa", "P_Pa",
                          "dux_dz_per_s", "inertial_number", "friction_tau_over_P"});
      // Plotted DEM points: where there are grains (φ > 0.01); above the surface
      // the averaged u mixes frames with and without a particle in reach.
      std::vector<double> zd, u_fit_curve, u_cont_curve, hydro_curve, zd_dem, ux_dem, phi_dem, szz_dem, tau_dem;
      for (std::size_t k = 0; k < p.z.size(); ++k)
        {
          const double zeta   = p.z[k] - z_base;
          const double inside = zeta >= 0 && zeta <= H;
          const double ufit   = inside ? fit.slip + fit.amplitude * calibration::bagnold_shape(p.z[k], z_base, H) : 0.0;
          const double ucont  = inside ? continuum_chute->velocity(zeta) : 0.0;
          const double hyd    = p.z[k] <= h ? rho_p * phi_b * g * std::cos(theta) * (h - p.z[k]) : 0.0;
          const double P      = p.pressure[k];
          const double I      = P > 0 ? std::abs(p.shear_rate[k]) * d / std::sqrt(P / rho_p) : 0.0;
          table.add_row({p.z[k], zeta / d, p.solid_fraction[k], p.velocity[k], ufit, ucont, p.normal_stress[k], hyd,
                         p.shear_stress[k], P, p.shear_rate[k], I, P > 0 ? p.shear_stress[k] / P : 0.0});
          if (p.solid_fraction[k] > 0.01)
            {
              zd_dem.push_back(zeta / d);
              ux_dem.push_back(p.velocity[k]);
              phi_dem.push_back(p.solid_fraction[k]);
              szz_dem.push_back(p.normal_stress[k]);
              tau_dem.push_back(p.shear_stress[k]);
            }
          if (inside)
            {
              zd.push_back(zeta / d);
              u_fit_curve.push_back(ufit);
              u_cont_curve.push_back(ucont);
              hydro_curve.push_back(hyd);
            }
        }
      if (!ctx.is_root())
        return;
      table.write_csv(ctx.path("dem-chute-profile.csv"));
      cg::write_fields(ctx.path("dem-chute-cg.csv"), *grainer, *avg);
      series_table.write_csv(ctx.path("dem-chute-series.csv"));
      io::Plot pu("DEM chute, theta = " + fmt(c.geometry.inclination, 3) + " deg: velocity", "u_x [m/s]",
                  "(z - z_base) / d");
      pu.add({"DEM (CG, w = " + fmt(c.cg_width, 2) + " d)", ux_dem, zd_dem, "o"})
        .add({"Bagnold fit u_0 + A[1-(1-z/h)^1.5]", u_fit_curve, zd, "-"})
        .add({"continuum mu(I) (calibration.prm), I = " + fmt(continuum_chute->inertial_number(), 3), u_cont_curve, zd,
              "--"});
      pu.write_png(ctx.path("dem-chute-velocity.png"));
      const std::vector<double> phi_line(zd.size(), phi_b),
        phi_I(zd.size(), dilatancy->solid_fraction(continuum_chute->inertial_number()));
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


    void DemChuteScene::write_summary(RunContext &ctx) const
    {
      const double u_surface = fit.surface_velocity, u_cont_surface = continuum_chute->surface_velocity();
      io::Json    &s = ctx.summary();
      s["n_spheres"]                  = double(chute->n_mobile);
      s["n_base_spheres"]             = double(chute->base.count);
      s["inclination_deg"]            = c.geometry.inclination;
      s["tan_inclination"]            = std::tan(theta);
      s["time_step_s"]                = dt;
      s["time_unit_s"]                = tau;
      s["steady_start_tau"]           = t_steady / tau;
      s["steady_detected_tau"]        = t_detect / tau;
      s["mean_velocity_m_per_s"]      = flow.velocity.mean;
      s["mean_velocity_standard_error"] = flow.velocity.standard_error;
      s["averaging_frames"]           = double(avg->n_samples());
      s["averaging_time_tau"]         = (avg->last_time() - avg->first_time()) / tau;
      s["cg_width_d"]                 = c.cg_width;
      s["base_height_m"]              = z_base;
      s["surface_height_m"]           = surface.height;
      s["flow_depth_d"]               = H / d;
      s["solid_fraction_bulk"]        = surface.solid_fraction;
      s["solid_fraction_thesis"]      = 0.55; // thesis Fig. 3.3 caption and Fig. 5.5b (LIGGGHTS, same set-up)
      s["friction_tau_over_szz"]      = bulk.friction_normal;
      s["acceleration_fit_m_per_s2"]  = acceleration;
      s["acceleration_momentum_balance_m_per_s2"] = g * std::cos(theta) * (std::tan(theta) - bulk.friction_normal);
      s["friction_tau_over_P"]        = bulk.friction_pressure;
      s["inertial_number_local_bulk"] = bulk.inertial_number;
      s["mu_of_I_residual_bulk"]      = bulk.friction_residual;
      s["hydrostatic_error_max_relative"] = bulk.hydrostatic_error;
      s["bagnold_slip_m_per_s"]       = fit.slip;
      s["bagnold_amplitude_m_per_s"]  = fit.amplitude;
      s["surface_velocity_dem_m_per_s"] = u_surface;
      s["surface_velocity_over_sqrt_gd"] = u_surface / std::sqrt(g * d);
      s["bagnold_residual_rms_relative"] = fit.residual_rms / u_surface;
      s["bagnold_residual_max_relative"] = fit.residual_max / u_surface;
      s["inertial_number_bagnold_fit"] = I_fit;
      s["continuum_mu_s"]             = law.mu_s;
      s["continuum_mu_2"]             = law.mu_2;
      s["continuum_I_0"]              = law.I_0;
      s["continuum_flowing"]          = continuum_chute->flowing();
      s["inertial_number_continuum"]  = continuum_chute->inertial_number();
      s["surface_velocity_continuum_m_per_s"] = u_cont_surface;
      s["velocity_ratio_dem_to_continuum"] = u_cont_surface > 0 ? u_surface / u_cont_surface : 0.0;
      s["solid_fraction_continuum"]   = dilatancy->solid_fraction(continuum_chute->inertial_number());
      s["snapshots"]                  = double(n_snapshots);
      s["base"]                       = c.geometry.base == dem::RoughBase::Kind::random ? "random" : "lattice";
      s["base_coverage"]              = chute->base.coverage;
      // Over the averaging window (dem/layering.h; docs/theory/dem.md §11).
      s["layering_order_base"]        = analysis::mean(layering_base_avg);
      s["layering_order_bulk"]        = analysis::mean(layering_bulk_avg);
      s["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();

      ctx.log() << "  flow depth " << fmt(H / d) << " d, bulk phi = " << fmt(surface.solid_fraction)
                << ", tau/szz = " << fmt(bulk.friction_normal) << " (tan theta = " << fmt(std::tan(theta))
                << "), hydrostatic within " << fmt(100 * bulk.hydrostatic_error, 2)
                << " %\n  Bagnold fit: u_0 = " << fmt(fit.slip) << " m/s, A = " << fmt(fit.amplitude)
                << " m/s, rms residual " << fmt(100 * fit.residual_rms / u_surface, 2) << " % of u_s, I = "
                << fmt(I_fit) << "\n  continuum mu(I): I = " << fmt(continuum_chute->inertial_number())
                << ", u_s = " << fmt(u_cont_surface) << " m/s (DEM " << fmt(u_surface)
                << " m/s); local DEM I = " << fmt(bulk.inertial_number)
                << ", mu - mu_cal(I) = " << fmt(bulk.friction_residual) << "\n  layering order "
                << fmt(analysis::mean(layering_base_avg), 3) << " near the base, " << fmt(analysis::mean(layering_bulk_avg), 3)
                << " in the bulk\n";
    }

    void DemChuteScene::write_interrupted(RunContext &ctx)
    {
      dem::DemSystem      &sys = chute->system;
      const dem::FlowState f   = dem::mean_flow_state(sys.particles());
      const auto           lay = layering_now();
      io::Json            &s   = ctx.summary();
      s["interrupted_during"]          = phase;
      s["time_reached_tau"]            = sys.time() / tau;
      s["steps"]                       = double(sys.step_count());
      s["n_spheres"]                   = double(chute->n_mobile);
      s["n_base_spheres"]              = double(chute->base.count);
      s["base_coverage"]               = chute->base.coverage;
      s["mean_velocity_last_m_per_s"]  = f.mean_velocity;
      s["kinetic_energy_last_J_per_kg"] = f.kinetic_energy;
      s["layering_order_base"]         = lay[0].order;
      s["layering_order_bulk"]         = lay[1].order;
      s["state_checkpoint"]            = "dem-chute-state.ckp";
      if (ctx.is_root())
        {
          series_table.write_csv(ctx.path("dem-chute-series.csv"));
          sys.save_checkpoint(ctx.path("dem-chute-state.ckp"), {{"time_tau", {sys.time() / tau}}});
        }
      snapshot(ctx);
      ctx.log() << "dem_chute: stopped at t = " << fmt(sys.time() / tau) << " sqrt(d/g), U = "
                << fmt(f.mean_velocity) << " m/s, " << layering_text(lay)
                << "; series, snapshot and dem-chute-state.ckp written\n";
    }
  } // namespace

  std::unique_ptr<Scene> make_dem_chute_scene() { return std::make_unique<DemChuteScene>(); }
} // namespace granular
