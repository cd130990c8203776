// Scene `rayleigh_taylor`: a heavy granular layer over a light one in a
// closed box (thesis ch. 6), two-phase continuum flow on an interface-
// adaptive mesh (continuum/two_phase_flow.h), fluidised by a gas that
// carries part of each medium's weight (fluidization/fluidization_model.h).
// At every output time the phase is sampled on a uniform grid and handed to
// the interface analysis (analysis/): z(x), its spectrum A(k, t); at the end
// every mode's growth rate n(k), the fastest k_c, the onset time and the
// yield parameter Y, beside the linear theory for the same box.
#include "fingering_report.h"
#include "rayleigh_taylor_record.h"
#include "rayleigh_taylor_setup.h"
#include "scene_checkpoint.h"

#include <granular/analysis/fingering_analysis.h>
#include <granular/analysis/grid_field.h>
#include <granular/analysis/growth_fit.h>
#include <granular/analysis/interface.h>
#include <granular/analysis/interface_history.h>
#include <granular/analysis/series_statistics.h>
#include <granular/analysis/spectrum.h>
#include <granular/continuum/checkpoint_location.h>
#include <granular/continuum/two_phase_flow.h>
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/io/atomic_file.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>
#include <granular/stability/yield_criterion.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <cmath>
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;

    using Record = RayleighTaylorRecord;

    /// Entries a resumed run may set otherwise than the run that wrote the
    /// checkpoint: how long it runs, how often it writes fields and
    /// checkpoints, how tightly and how the linear and nonlinear systems are
    /// solved (the result changes only within the solver tolerances) — not
    /// what it computes up to the checkpoint.
    const std::vector<std::string> resumable_entries = {
      "Time stepping/End time", "Time stepping/Resume from checkpoint", "Time stepping/Checkpoint interval",
      "Rayleigh-Taylor/Field output interval", "Rayleigh-Taylor/Snapshots", "Output directory",
      "Stokes solver/Velocity preconditioner", "Stokes solver/Linear tolerance",
      "Stokes solver/Nonlinear tolerance", "Stokes solver/Maximum nonlinear iterations"};

    class RayleighTaylorScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override { RayleighTaylorSetup::declare_parameters(prm); }
      void parse_parameters(ParameterHandler &prm) override
      {
        setup.parse_parameters(prm);
        parameters = scene_checkpoint::result_parameters(prm, resumable_entries);
      }
      void run(RunContext &ctx) override;

    private:
      RayleighTaylorSetup                setup;
      RtPrediction                       prediction;
      std::map<std::string, std::string> parameters; ///< result_parameters() of this run

      /// Refuses (InputError) a checkpoint that cannot be resumed here, before
      /// anything is computed: damaged, of another scene, written with other
      /// result-relevant parameters, or at or after End time.
      void check_checkpoint(const RunContext &ctx) const;

      /// Where a run stands between steps: what is written next, and the
      /// wall time of the runs before a resume. Travels in the checkpoint.
      struct Progression
      {
        unsigned int  field_cycle = 0;
        double        next_field  = 0;
        unsigned long next_output = 1;
        double        wall_before = 0; ///< [s]
      };

      // run_in's phases, in the deal.II tutorials' manner.
      template <int dim>
      void run_in(RunContext &ctx);
      template <int dim>
      void start_or_resume(RunContext &ctx, continuum::TwoPhaseFlow<dim> &flow, Record &r, Progression &p) const;
      template <int dim>
      void record_step(RunContext &ctx, const continuum::TwoPhaseFlow<dim> &flow,
                       const continuum::TwoPhaseStepReport &st, double t_stop, Record &r, Progression &p,
                       Progress &progress) const;
      template <int dim>
      void write_fields(RunContext &ctx, const continuum::TwoPhaseFlow<dim> &flow, Progression &p) const;
      template <int dim>
      void sample(const continuum::TwoPhaseFlow<dim> &flow, double t, Record &r) const;
      void analyse(RunContext &ctx, Record &r, double wall_time, double min_cell) const;
      void write_plots(RunContext &ctx, const Record &r, const analysis::InterfaceHistory &history,
                       const analysis::FingeringAnalysis &fa) const;
      analysis::Basis basis() const;
    };

    analysis::Basis RayleighTaylorScene::basis() const
    {
      if (setup.spectrum_basis == "cosine")
        return analysis::Basis::cosine;
      if (setup.spectrum_basis == "fourier")
        return analysis::Basis::fourier;
      return setup.periodic_sides() ? analysis::Basis::fourier : analysis::Basis::cosine;
    }

    template <int dim>
    void RayleighTaylorScene::sample(const continuum::TwoPhaseFlow<dim> &flow, const double t, Record &r) const
    {
      const unsigned int nx = setup.interface_samples > 0 ?
                                setup.interface_samples :
                                std::max(64u, unsigned(std::lround(2 * setup.width / flow.min_cell_size())));
      const unsigned int nz = std::max(8u, unsigned(std::lround(nx * setup.height() / setup.width)));
      analysis::GridField field;
      field.nx = nx, field.nz = nz;
      field.dx = setup.width / nx, field.dz = setup.height() / nz;
      field.x0 = 0.5 * field.dx, field.z0 = 0.5 * field.dz;
      field.x_sampling = analysis::Sampling::cell_centres;
      field.values     = flow.sample_phase(nx, nz);
      const analysis::InterfaceProfile profile = analysis::extract_interface(field, 0.5, setup.wall_margin);
      const analysis::Spectrum spectrum = analysis::amplitude_spectrum(
        setup.spectrum_from_contour ? profile : analysis::equivalent_height_interface(field, setup.wall_margin), basis());
      std::vector<std::pair<double, double>> points;
      for (std::size_t i = 0; i < profile.x.size(); ++i)
        points.emplace_back(profile.x[i], profile.z[i]);
      r.add_sample(t, profile, spectrum, analysis::mean(flow.pressure_at(points)));
    }

    template <int dim>
    void RayleighTaylorScene::write_fields(RunContext &ctx, const continuum::TwoPhaseFlow<dim> &flow,
                                           Progression &p) const
    {
      flow.output_results(ctx.output_dir(), "rayleigh-taylor", p.field_cycle++);
    }

    template <int dim>
    void RayleighTaylorScene::start_or_resume(RunContext &ctx, continuum::TwoPhaseFlow<dim> &flow, Record &r,
                                              Progression &p) const
    {
      p.next_field = setup.field_interval;
      if (setup.stepping.resume)
        {
          // Everything up to the checkpoint comes from it: the state, the
          // series and the running figures (check_checkpoint() has vetted it).
          std::map<std::string, std::string> files;
          const auto numbers = flow.load_checkpoint(ctx.output_dir(), &files);
          r.restore(numbers, files, continuum::checkpoint::complete(ctx.output_dir()));
          p.field_cycle = static_cast<unsigned int>(numbers.at("run_field_cycle"));
          p.next_field  = numbers.at("run_next_field");
          p.next_output = static_cast<unsigned long>(numbers.at("run_next_output"));
          p.wall_before = numbers.at("run_wall_time_s");
          ctx.log() << "rayleigh_taylor: resumed from the checkpoint at t = " << flow.time() << " s, step "
                    << flow.step_number() << ", " << flow.n_dofs() << " DoFs\n";
          return;
        }
      const auto   shape = setup.interface_shape();
      const double w     = setup.interface_width;
      flow.start([&](const dealii::Point<dim> &q) {
        const double f = shape(q[0], dim == 3 ? q[1] : 0.0), s = q[dim - 1] - f;
        if (w > 0)
          return 0.5 * (1 + std::tanh(s / w));
        return s > 0 ? 1.0 : s < 0 ? 0.0 : 0.5;
      });
      const continuum::TwoPhaseStepReport m = flow.measure();
      r.volume0_heavy = m.volume_heavy, r.volume0_light = m.volume_light, r.dofs_max = m.n_dofs;
      ctx.log() << "rayleigh_taylor: " << dim << "D, " << flow.n_dofs() << " DoFs, finest cell "
                << flow.min_cell_size() * 1e3 << " mm, heavy volume " << r.volume0_heavy << ", light "
                << r.volume0_light << "\n";
      write_fields(ctx, flow, p);
      sample(flow, 0.0, r);
      if (prediction.available)
        {
          // Follow the box mode the theory calls fastest in the per-step series.
          const auto &k = r.spectra.front().k;
          for (std::size_t mode = 0; mode < k.size(); ++mode)
            if (std::abs(k[mode] - prediction.k_c_per_m) < std::abs(k[r.tracked_mode] - prediction.k_c_per_m))
              r.tracked_mode = mode;
        }
    }

    template <int dim>
    void RayleighTaylorScene::record_step(RunContext &ctx, const continuum::TwoPhaseFlow<dim> &flow,
                                          const continuum::TwoPhaseStepReport &st, const double t_stop, Record &r,
                                          Progression &p, Progress &progress) const
    {
      // The phase field is 0 in the light medium and 1 in the heavy one, up to
      // the few per cent a diffuse interface over- and undershoots. Half a
      // unit beyond is no longer an interface (the analysis would read such
      // values as empty space): the advection has broken down.
      if (!(st.phase_min > -0.5 && st.phase_max < 1.5))
        {
          std::ostringstream m;
          m << "rayleigh_taylor: the phase field left [-0.5, 1.5] (min " << st.phase_min << ", max "
            << st.phase_max << ") at step " << st.flow.step << ", t = " << st.flow.time
            << " s, dt = " << st.flow.time_step << " s, max |u| = " << st.u_max
            << " m/s; the advection is under-resolved: try a smaller Time stepping/Maximum time step or "
               "CFL number, a wider Initial interface/Width, or a finer Adaptive refinement/Maximum level";
          throw NumericalFailure(m.str());
        }
      ++r.steps;
      r.linear += st.flow.linear_iterations;
      r.nonlinear += st.flow.nonlinear_iterations;
      r.rejected += st.flow.rejected_attempts;
      r.dofs_max = std::max(r.dofs_max, st.n_dofs);
      if (setup.darcy_gas())
        {
          ctx.summary()["gas_floor_pressure_final_Pa"] = st.gas_floor_pressure;
          ctx.summary()["gas_picard_iterations_last"]  = int(st.gas_iterations);
          r.gas_wall_time += st.gas_wall_time;
          ctx.summary()["gas_wall_time_s"] = r.gas_wall_time;
        }
      const double eh = (st.volume_heavy - r.volume0_heavy) / r.volume0_heavy;
      const double el = (st.volume_light - r.volume0_light) / r.volume0_light;
      r.max_volume_error_heavy = std::max(r.max_volume_error_heavy, std::abs(eh));
      r.max_volume_error_light = std::max(r.max_volume_error_light, std::abs(el));
      r.max_overshoot          = std::max(r.max_overshoot, st.phase_max - 1);
      r.max_undershoot         = std::max(r.max_undershoot, -st.phase_min);
      if (st.v_rms > r.v_rms_max)
        r.v_rms_max = st.v_rms, r.t_at_v_rms_max = st.flow.time;
      if (st.flow.time == t_stop)
        {
          sample(flow, st.flow.time, r);
          ++p.next_output;
        }
      const double a_c = r.spectra.back().amplitude.at(r.tracked_mode);
      r.statistics.add_row({double(st.flow.step), st.flow.time, st.flow.time_step,
                            std::isfinite(st.flow.cfl_time_step) ? st.flow.cfl_time_step : 0.0, st.v_rms, st.u_max,
                            st.volume_heavy, st.volume_light, eh, el, st.phase_min, st.phase_max, r.amplitude.back(),
                            a_c, double(st.n_dofs), double(st.flow.nonlinear_iterations),
                            double(st.flow.linear_iterations), double(st.phase_iterations), double(st.gas_iterations),
                            double(st.flow.rejected_attempts), st.flow.wall_time});
      std::ostringstream detail;
      detail << "t = " << st.flow.time << " s, dt = " << st.flow.time_step << " s, " << st.n_dofs << " DoFs, "
             << st.flow.linear_iterations << " FGMRES, v_rms " << st.v_rms << " m/s";
      progress.update(st.flow.time, detail.str());
      if (setup.field_interval > 0 && st.flow.time >= p.next_field * (1 - 1e-12))
        {
          write_fields(ctx, flow, p);
          while (p.next_field <= st.flow.time * (1 + 1e-12))
            p.next_field += setup.field_interval;
        }
    }

    template <int dim>
    void RayleighTaylorScene::run_in(RunContext &ctx)
    {
      const auto start    = std::chrono::steady_clock::now();
      const auto material = setup.make_material<dim>();
      continuum::TwoPhaseFlow<dim> flow(ctx.comm(), setup.geometry(), setup.boundary_conditions, material,
                                        setup.stokes, setup.stepping, setup.two_phase);
      if (setup.darcy_gas())
        flow.enable_darcy_gas(setup.darcy_gas_parameters());
      // Adapted meshes rebuilt in the order a resume rebuilds them in: a
      // resumed run then goes on bit for bit as the uninterrupted one.
      flow.set_scratch_directory(ctx.output_dir());
      Record      r;
      Progression p;
      start_or_resume(ctx, flow, r, p);
      const auto wall = [&] {
        return p.wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      };
      // The series travel in the checkpoint: a kill between the writes of
      // the CSV files loses nothing, and a resumed run reports what the
      // uninterrupted run would have.
      const auto write_checkpoint = [&] {
        std::map<std::string, double> numbers = r.checkpoint_numbers();
        numbers.insert({{"run_field_cycle", double(p.field_cycle)},
                        {"run_next_field", p.next_field},
                        {"run_next_output", double(p.next_output)},
                        {"run_wall_time_s", wall()}});
        std::map<std::string, std::string> files = r.checkpoint_files();
        files["parameters.txt"] = scene_checkpoint::as_lines(parameters);
        flow.save_checkpoint(ctx.output_dir(), numbers, files);
      };
      const bool checkpoints = setup.stepping.checkpoint_interval > 0;

      const double end   = setup.stepping.end_time;
      const auto   n_out = static_cast<unsigned long>(std::llround(end / setup.output_interval));
      Progress     progress("rayleigh_taylor", end, ctx.is_root());
      const auto   write_series = [&] {
        if (ctx.is_root())
          {
            r.statistics.write_csv(ctx.path("statistics.csv"));
            r.interface.write_csv(ctx.path("interface.csv"));
            r.spectrum.write_csv(ctx.path("spectrum.csv"));
          }
      };
      const auto write_all = [&](double wall_time) {
        write_series();
        analyse(ctx, r, wall_time, flow.min_cell_size());
      };
      try
        {
          while (!flow.finished())
            {
              const double t_stop = p.next_output >= n_out ? end : p.next_output * setup.output_interval;
              record_step(ctx, flow, flow.step(t_stop), t_stop, r, p, progress);
              if (checkpoints && flow.step_number() % setup.stepping.checkpoint_interval == 0)
                {
                  // The CSV series with it: a run killed without warning
                  // (kill -9, a node lost) keeps them up to here.
                  write_checkpoint();
                  write_series();
                }
            }
        }
      catch (const NumericalFailure &)
        {
          // The last good state stays: everything recorded so far is written
          // (and the last checkpoint is the last good state's or older).
          write_all(wall());
          throw;
        }
      catch (const Interrupted &)
        {
          // Ctrl-C or a batch system's SIGTERM: the same, with a checkpoint
          // of this state to resume from, and the driver marks the summary
          // "interrupted".
          if (checkpoints)
            write_checkpoint();
          write_fields(ctx, flow, p);
          write_all(wall());
          throw;
        }
      progress.finish();
      // The end state too, so that a run can be extended to a later End time.
      if (checkpoints)
        write_checkpoint();
      write_fields(ctx, flow, p);
      write_all(wall());
    }

    void RayleighTaylorScene::check_checkpoint(const RunContext &ctx) const
    {
      namespace fs = std::filesystem;
      std::map<std::string, std::string> files;
      const auto     state = setup.dimension == 2 ?
                               continuum::TwoPhaseFlow<2>::read_checkpoint(ctx.output_dir(), &files) :
                               continuum::TwoPhaseFlow<3>::read_checkpoint(ctx.output_dir(), &files);
      const fs::path where = continuum::checkpoint::complete(ctx.output_dir());
      if (files.count("parameters.txt") == 0)
        throw InputError("Resume from checkpoint: " + (where / "parameters.txt").string() +
                         " is missing: not a checkpoint of rayleigh_taylor");
      for (const char *key : {"run_field_cycle", "run_next_field", "run_next_output", "run_wall_time_s"})
        if (state.count(key) == 0 || !(state.at(key) >= 0))
          throw InputError("Resume from checkpoint: " + (where / "state").string() + " lacks '" + key +
                           "' (or it is negative): not a checkpoint of this version of rayleigh_taylor");
      Record probe; // the series and running figures, read as the resume will
      probe.restore(state, files, where);
      scene_checkpoint::require_same_parameters(parameters, files.at("parameters.txt"), where / "parameters.txt",
                                                resumable_entries);
      if (!(state.at("time") < setup.stepping.end_time))
        throw InputError("Time stepping/End time = " + std::to_string(setup.stepping.end_time) +
                         " s is not after the time of the checkpoint " + (where / "state").string() + " (t = " +
                         std::to_string(state.at("time")) + " s): nothing is left to compute; set a later "
                         "End time");
    }

    void RayleighTaylorScene::run(RunContext &ctx)
    {
      if (setup.stepping.resume)
        {
          check_checkpoint(ctx); // before anything is computed or written
          // What a killed run was writing when it died goes; the files it
          // had committed are what the checkpoint continues.
          if (ctx.is_root())
            if (const std::size_t n = io::remove_stale_temporaries(ctx.output_dir()))
              ctx.log() << "rayleigh_taylor: removed " << n << " temporary file(s) of the interrupted run\n";
        }
      io::Json &s = ctx.summary();
      prediction  = setup.predict();
      s["dimension"]            = int(setup.dimension);
      s["fluidization"]         = setup.fluidization.describe();
      s["gas_flow"]             = fluidization::to_string(setup.fluidization.flow);
      s["superficial_velocity_m_per_s"] = setup.fluidization.superficial_velocity;
      s["law_pressure_floor_Pa"] = setup.law_pressure_floor(); // Minimum pressure or the agitation pressure
      if (setup.darcy_gas())
        s["gas_floor_pressure_columns_Pa"] = setup.column_floor_pressure();
      s["support_fraction_heavy"] = setup.support.heavy;
      s["support_fraction_light"] = setup.support.light;
      // The weights that drive (with the Darcy gas: the whole weights).
      s["net_weight_heavy_N_per_m3"] = setup.net_weight(setup.heavy, setup.driving_support().heavy);
      s["net_weight_light_N_per_m3"] = setup.net_weight(setup.light, setup.driving_support().light);
      s["drag_heavy_lateral_kg_per_m3_s"]  = setup.drag(true).lateral;
      s["drag_heavy_vertical_kg_per_m3_s"] = setup.drag(true).vertical;
      s["drag_light_lateral_kg_per_m3_s"]  = setup.drag(false).lateral;
      s["drag_light_vertical_kg_per_m3_s"] = setup.drag(false).vertical;
      s["inertia"]              = setup.stepping.inertia;
      s["heavy_law"]            = setup.heavy.law_name;
      s["light_law"]            = setup.light.law_name;
      if (prediction.available)
        {
          s["theory_k_c_per_mm"]    = prediction.k_c_per_m * 1e-3;
          s["theory_lambda_c_mm"]   = 1e3 / prediction.k_c_per_m;
          s["theory_n_c_per_s"]     = prediction.n_c_per_s;
          s["theory_driving_gravity_m_per_s2"] = prediction.driving_gravity;
          // Between the box modes, the same way as the measured k_c.
          const auto  &kt = prediction.k_per_m, &nt = prediction.n_per_s;
          std::size_t  j  = 0;
          for (std::size_t i = 1; i < nt.size(); ++i)
            if (nt[i] > nt[j])
              j = i;
          if (j > 0 && j + 1 < nt.size())
            s["theory_k_c_interpolated_per_mm"] =
              1e-3 * analysis::parabola_vertex({kt[j - 1], kt[j], kt[j + 1]}, {nt[j - 1], nt[j], nt[j + 1]});
        }
      else
        s["theory"] = prediction.why_not;
      if (setup.dimension == 2)
        run_in<2>(ctx);
      else
        run_in<3>(ctx);
    }

    void RayleighTaylorScene::analyse(RunContext &ctx, Record &r, const double wall_time, const double min_cell) const
    {
      io::Json &s = ctx.summary();
      s["steps"]                     = r.steps;
      s["wall_time_s"]               = wall_time;
      s["dofs_max"]                  = r.dofs_max;
      s["linear_iterations"]         = r.linear;
      s["nonlinear_iterations"]      = r.nonlinear;
      s["rejected_attempts"]         = r.rejected;
      s["linear_iterations_per_step"] = r.steps ? double(r.linear) / r.steps : 0.0;
      s["volume_error_heavy"]        = r.max_volume_error_heavy;
      s["volume_error_light"]        = r.max_volume_error_light;
      s["phase_overshoot_max"]       = r.max_overshoot;
      s["phase_undershoot_max"]      = r.max_undershoot;
      s["v_rms_max"]                 = r.v_rms_max;
      s["t_at_v_rms_max"]            = r.t_at_v_rms_max;
      s["interface_amplitude_initial_m"] = r.amplitude.front();
      s["interface_amplitude_final_m"]   = r.amplitude.back();
      const std::vector<double> vh = r.statistics.column("volume_heavy_m");
      s["volume_heavy_final_m"] = vh.empty() ? r.volume0_heavy : vh.back();
      FingeringReportOptions o;
      o.fit = setup.fit;
      // Default: 8 finest cells, and no shorter than the seeded noise. Modes
      // outside the seeded band start at round-off and grow by the coupling
      // of seeded ones, at the sum of their rates: not linear growth.
      o.fit.minimum_wavelength = o.fit.minimum_wavelength > 0 ?
                                   o.fit.minimum_wavelength :
                                   std::max(8 * min_cell, setup.shortest_seeded_wavelength() * (1 - 1e-9));
      o.seeded_wavelength = setup.seeded_wavelength;
      o.plot_prefix       = "rayleigh-taylor";
      o.snapshots         = setup.snapshots;
      // Y with the net weight difference the gas leaves the two media.
      o.yield.rho_H = setup.heavy.bulk_density(), o.yield.rho_L = setup.light.bulk_density(), o.yield.phi = 1.0;
      const double dr = o.yield.rho_H - o.yield.rho_L;
      o.yield.g       = dr > 0 ? (setup.net_weight(setup.heavy, setup.driving_support().heavy) -
                            setup.net_weight(setup.light, setup.driving_support().light)) / dr :
                                 0.0;
      o.yield.mu_s   = setup.yield_mu_s;
      o.yield.Y_c    = setup.yield_critical;
      o.full_gravity = setup.fluidization.gravity; // for the whole-contrast Y
      FingeringTheory theory;
      theory.available = prediction.available;
      theory.k_per_m   = prediction.k_per_m;
      theory.n_per_s   = prediction.n_per_s;
      const FingeringReport report =
        write_fingering_report(ctx, {r.times, r.spectra, r.profiles, r.pressure, r.amplitude}, theory, o);
      const analysis::FingeringAnalysis      &fa   = report.analysis;
      const std::vector<analysis::GrowthFit> &fits = fa.fits;
      const auto                             &k    = fa.k;
      const std::size_t                       mode_c  = fa.mode_c;
      const bool                              growing = fa.growing;
      ctx.log() << "rayleigh_taylor: " << r.steps << " steps, " << r.linear << " FGMRES iterations, "
                << wall_time << " s; volume errors heavy " << r.max_volume_error_heavy << ", light "
                << r.max_volume_error_light << "; "
                << (growing ? "fastest growing lambda = " + std::to_string(1e3 / k[mode_c]) + " mm, n = " +
                                std::to_string(fits[mode_c].growth_rate) + " 1/s" :
                              std::string("no growing mode"))
                << (prediction.available ? ", theory lambda_c = " + std::to_string(1e3 / prediction.k_c_per_m) +
                                             " mm, n_c = " + std::to_string(prediction.n_c_per_s) + " 1/s" :
                                           std::string())
                << "\n";
      if (!ctx.is_root())
        return;
      write_plots(ctx, r, report.history, fa);
    }

    void RayleighTaylorScene::write_plots(RunContext &ctx, const Record &r, const analysis::InterfaceHistory &,
                                          const analysis::FingeringAnalysis &) const
    {
      // The interface, amplitude and dispersion plots are the shared
      // fingering report's; the velocity history is this scene's own.
      io::Plot vrms("Root-mean-square velocity", "t [s]", "v_rms [m/s]");
      vrms.add({"v_rms", r.statistics.column("time_s"), r.statistics.column("v_rms_m_per_s"), "-"}).log_y();
      vrms.write_png(ctx.path("rayleigh-taylor-vrms.png"));
    }
  } // namespace

  std::unique_ptr<Scene> make_rayleigh_taylor_scene()
  {
    return std::make_unique<RayleighTaylorScene>();
  }
} // namespace granular
