// Scene `chute_startup`: start-up from rest of the inclined-chute flow
// (the chute_flow geometry: periodic along the slope, no-slip base,
// traction-free surface, solution pressure floored at Minimum pressure),
// integrated in time by the continuum solver (TimeStepper: BDF2, adaptive)
// and compared at the output times with the independent 1D reference
// continuum::ChuteStartup1D (finite volumes in z, SUNDIALS ARKStep, tight
// tolerance, fine grid): surface velocity u(h, t) and the profile error.
//
// With "Time step study" set, it runs the fixed steps listed instead and
// writes the time-accuracy table: error against the reference and the
// difference between successive step sizes (self-convergence), whose ratio
// gives the observed order in Δt, against Δt and against wall time.
#include "continuum_solver_parameters.h"
#include "scene_checkpoint.h"

#include <granular/analysis/convergence.h>
#include <granular/analysis/series_statistics.h>
#include <granular/continuum/checkpoint_location.h>
#include <granular/continuum/chute_problem.h>
#include <granular/continuum/chute_startup_reference.h>
#include <granular/continuum/time_stepper.h>
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>
#include <granular/core/parameter_file.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/io/atomic_file.h>
#include <granular/io/csv.h>
#include <granular/io/json.h>
#include <granular/io/plot.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/rheology_factory.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <mpi.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    /// The 1D reference at every output time (velocity at its nodes).
    struct Reference
    {
      std::vector<double>              z;
      std::vector<double>              times;
      std::vector<std::vector<double>> u;
      double                           wall_time = 0;
      continuum::ChuteStartupStatistics statistics;
    };

    /// What one transient run gives at the output times.
    struct RunResult
    {
      double                           time_step = 0; ///< the fixed step of a study run
      std::vector<double>              surface_fe, surface_error, l2_error, max_error;
      std::vector<std::vector<double>> profiles; ///< FE u at the reference nodes
      double                           wall_time = 0;
      unsigned long                    steps = 0, nonlinear = 0, linear = 0, rejected = 0;
    };

    /// Entries a resumed run may set otherwise than the run that wrote the
    /// checkpoint: they change how long it runs and what it writes, not
    /// the result up to the checkpoint.
    const std::vector<std::string> resumable_entries = {
      "Time stepping/End time", "Time stepping/Resume from checkpoint", "Time stepping/Checkpoint interval",
      "Chute startup/Field output interval", "Output directory"};

    /// The chute_startup numbers a checkpoint carries besides the stepper's.
    const char *const run_counters[] = {"next_output", "field_cycle", "run_steps", "run_nonlinear",
                                        "run_linear",  "run_rejected"};
    const char *const output_figures[] = {"surface_fe", "surface_error", "l2_error", "max_error"};

    /// The per-step series of the main run.
    const std::vector<std::string> series_columns{"step", "time_s", "time_step_s", "cfl_time_step_s",
                                                  "nonlinear_iterations", "linear_iterations",
                                                  "rejected_attempts", "final_residual", "wall_time_s",
                                                  "surface_velocity_m_per_s"};

    std::string output_key(std::size_t k, const char *figure)
    {
      return "output_" + std::to_string(k) + "_" + figure;
    }

    class ChuteStartupScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      continuum::ChuteSetup                    setup;
      continuum::StokesParameters                settings;
      continuum::TimeSteppingParameters          stepping;
      std::shared_ptr<rheology::ViscosityLaw>  law;
      std::optional<rheology::MuOfIParameters> mu_of_i;
      double                                   output_interval = 0.05;
      unsigned int                             field_interval  = 50;
      unsigned int                             reference_cells = 400;
      double                                   reference_tolerance = 1e-10;
      std::vector<double>                      study_steps;
      std::map<std::string, std::string>       parameters; ///< result_parameters() of this run

      /// Refuses (InputError) a checkpoint that cannot be resumed here:
      /// damaged, of another scene, written with other result-relevant
      /// parameters, or at or after End time. Before anything is computed.
      void      check_checkpoint(const RunContext &ctx) const;
      Reference compute_reference(RunContext &ctx) const;
      RunResult run_transient(RunContext &ctx, const continuum::TimeSteppingParameters &s,
                              const Reference &ref, double scale, bool main_run) const;
      // The parts of run_transient().
      struct Transient;
      void      resume(RunContext &ctx, continuum::TimeStepper<2> &stepper, Transient &run) const;
      void      save(RunContext &ctx, continuum::TimeStepper<2> &stepper, const Transient &run) const;
      void      record_output(continuum::StokesProblem<2> &problem, const Reference &ref, double scale,
                              Transient &run) const;
      void      write_comparison(RunContext &ctx, const Reference &ref, const RunResult &r) const;
      void      write_study(RunContext &ctx, const std::vector<RunResult> &runs, double scale) const;
    };

    void ChuteStartupScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection("Chute startup");
      continuum::ChuteSetup::declare_parameters(prm);
      prm.declare_entry("Output interval", "0.05", Patterns::Double(1e-9, 1e9),
                        "[s] The FE profile is compared with the reference at multiples of this time "
                        "(the time steps are evened out to hit them).");
      prm.declare_entry("Field output interval", "50", Patterns::Integer(0, 1000000000),
                        "[steps] Write chute-startup.pvd/.pvtu every this many steps (and at the end); "
                        "0: never.");
      prm.declare_entry("Reference cells", "400", Patterns::Integer(2, 100000),
                        "[-] Finite-volume cells of the 1D ARKode reference over h.");
      prm.declare_entry("Reference tolerance", "1e-10", Patterns::Double(1e-14, 1e-3),
                        "[-] Relative tolerance of the reference's ARKode integration (absolute: this "
                        "times 1e-2 m/s).");
      prm.declare_entry("Time step study", "", Patterns::List(Patterns::Double(1e-12, 1e6), 0, 16),
                        "[s] Non-empty: instead of one adaptive run, one run per listed fixed step "
                        "(each should divide the Output interval) and the time-accuracy table "
                        "chute-startup-convergence.csv/.png.");
      prm.leave_subsection();
      scenes::declare_continuum_solver_parameters(prm, scenes::Stepping::transient);
    }

    void ChuteStartupScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Chute startup");
      setup.parse_parameters(prm, "Chute startup");
      if (!(setup.angle > 0) || !(setup.gravity > 0))
        throw InputError("Chute startup/Inclination and Chute startup/Gravity must be > 0: the start-up "
                         "needs a driving force");
      output_interval          = prm.get_double("Output interval");
      field_interval           = prm.get_integer("Field output interval");
      reference_cells          = prm.get_integer("Reference cells");
      reference_tolerance      = prm.get_double("Reference tolerance");
      study_steps              = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get("Time step study")));
      prm.leave_subsection();
      settings.parse_parameters(prm);
      stepping.parse_parameters(prm);
      const rheology::Rheology rh = rheology::create_rheology(prm);
      law                         = rh.law;
      mu_of_i                     = rh.parameters.mu_of_i;
      if (mu_of_i)
        setup.set_grains(mu_of_i->grain_density, mu_of_i->grain_diameter);
      if (output_interval > stepping.end_time)
        throw InputError("Chute startup/Output interval: must be <= Time stepping/End time (" +
                         std::to_string(stepping.end_time) + " s), got " + std::to_string(output_interval));
      for (const double dt : study_steps)
        {
          const double n = output_interval / dt;
          if (std::abs(n - std::round(n)) > 1e-9 * n)
            throw InputError("Chute startup/Time step study: each step must divide the Output interval (" +
                             std::to_string(output_interval) + " s); " + std::to_string(dt) + " s does not");
        }
      if (stepping.resume && !study_steps.empty())
        throw InputError("Time stepping/Resume from checkpoint: not available with a Time step study");
      parameters = scene_checkpoint::result_parameters(prm, resumable_entries);
    }

    void ChuteStartupScene::check_checkpoint(const RunContext &ctx) const
    {
      namespace fs = std::filesystem;
      std::map<std::string, std::string> files;
      const auto     state = continuum::TimeStepper<2>::read_checkpoint(ctx.output_dir(), &files);
      const fs::path where = continuum::checkpoint::complete(ctx.output_dir());
      for (const char *name : {"parameters.txt", "chute-startup-series.csv"})
        if (files.count(name) == 0)
          throw InputError("Resume from checkpoint: " + (where / name).string() +
                           " is missing: not a checkpoint of chute_startup");
      std::vector<std::string> keys(std::begin(run_counters), std::end(run_counters));
      const double             n_outputs = state.count("next_output") ? state.at("next_output") : 0;
      for (std::size_t k = 0; k < n_outputs && k < 1000000; ++k)
        for (const char *figure : output_figures)
          keys.push_back(output_key(k, figure));
      for (const auto &key : keys)
        if (state.count(key) == 0 || !(state.at(key) >= 0))
          throw InputError("Resume from checkpoint: " + (where / "state").string() + " lacks '" + key +
                           "' (or it is negative): not a checkpoint of this version of chute_startup");

      scene_checkpoint::require_same_parameters(parameters, files.at("parameters.txt"), where / "parameters.txt",
                                                resumable_entries);
      if (!(state.at("time") < stepping.end_time))
        throw InputError("Time stepping/End time = " + std::to_string(stepping.end_time) +
                         " s is not after the time of the checkpoint " + (where / "state").string() + " (t = " +
                         std::to_string(state.at("time")) + " s): nothing is left to compute; set a later "
                         "End time");
    }

    Reference ChuteStartupScene::compute_reference(RunContext &ctx) const
    {
      const auto                     start = std::chrono::steady_clock::now();
      continuum::ChuteStartupOptions rs;
      rs.geometry           = setup.geometry();
      rs.grain_density      = setup.particle_density;
      rs.n_cells            = reference_cells;
      rs.relative_tolerance = reference_tolerance;
      rs.absolute_tolerance = reference_tolerance * 1e-2;
      rs.max_steps          = 10000000;
      continuum::ChuteStartup1D model(*law, rs);
      Reference                ref;
      ref.z                    = model.nodes();
      const unsigned int n_out = static_cast<unsigned int>(std::round(stepping.end_time / output_interval));
      for (unsigned int k = 1; k <= n_out; ++k)
        {
          const double t = std::min(k * output_interval, stepping.end_time);
          model.advance_to(t);
          ref.times.push_back(t);
          ref.u.push_back(model.velocity());
        }
      ref.statistics = model.statistics();
      ref.wall_time  = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ctx.log() << "chute_startup: 1D reference (" << reference_cells << " cells, rtol " << reference_tolerance
                << "): " << ref.statistics.steps << " ARKode steps, " << ref.wall_time << " s\n";
      return ref;
    }

    /// What a transient run carries from step to step (and, for the main
    /// run, in its checkpoint besides the stepper's state).
    struct ChuteStartupScene::Transient
    {
      RunResult    r;
      io::Table    series{series_columns};
      unsigned int next_output = 0, field_cycle = 0;
      /// What the run had before its checkpoint (a resumed run carries on
      /// from these, so its figures and files are the uninterrupted run's).
      double                                wall_before = 0;
      std::chrono::steady_clock::time_point start;

      double wall_time() const
      {
        return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
    };

    void ChuteStartupScene::resume(RunContext &ctx, continuum::TimeStepper<2> &stepper, Transient &run) const
    {
      RunResult                         &r = run.r;
      std::map<std::string, std::string> files;
      const auto extra = stepper.load_checkpoint(ctx.output_dir(), &files);
      run.next_output  = static_cast<unsigned int>(extra.at("next_output"));
      run.field_cycle  = static_cast<unsigned int>(extra.at("field_cycle"));
      r.steps          = static_cast<unsigned long>(extra.at("run_steps"));
      r.nonlinear      = static_cast<unsigned long>(extra.at("run_nonlinear"));
      r.linear         = static_cast<unsigned long>(extra.at("run_linear"));
      r.rejected       = static_cast<unsigned long>(extra.at("run_rejected"));
      run.wall_before  = extra.count("run_wall_time_s") ? extra.at("run_wall_time_s") : 0.0;
      for (unsigned int k = 0; k < run.next_output; ++k)
        {
          r.surface_fe.push_back(extra.at(output_key(k, "surface_fe")));
          r.surface_error.push_back(extra.at(output_key(k, "surface_error")));
          r.l2_error.push_back(extra.at(output_key(k, "l2_error")));
          r.max_error.push_back(extra.at(output_key(k, "max_error")));
        }
      r.profiles.resize(run.next_output);
      // On resume the series' rows up to the checkpoint are kept.
      scene_checkpoint::read_exact_text(files.at("chute-startup-series.csv"), run.series,
                                        ctx.output_dir() / "checkpoint" / "chute-startup-series.csv");
      ctx.log() << "chute_startup: resumed from the checkpoint at t = " << stepper.time() << " s, step "
                << stepper.step_number() << "\n";
    }

    // The series travels in the checkpoint: a kill between its two writes
    // loses nothing. So do the figures of the output times so far, so that a
    // resumed run reports the uninterrupted run's.
    void ChuteStartupScene::save(RunContext &ctx, continuum::TimeStepper<2> &stepper, const Transient &run) const
    {
      const RunResult              &r = run.r;
      std::map<std::string, double> extra{
        {"next_output", double(run.next_output)}, {"field_cycle", double(run.field_cycle)},
        {"run_steps", double(r.steps)},           {"run_nonlinear", double(r.nonlinear)},
        {"run_linear", double(r.linear)},         {"run_rejected", double(r.rejected)},
        {"run_wall_time_s", run.wall_time()}};
      for (unsigned int k = 0; k < run.next_output; ++k)
        {
          extra[output_key(k, "surface_fe")]    = r.surface_fe[k];
          extra[output_key(k, "surface_error")] = r.surface_error[k];
          extra[output_key(k, "l2_error")]      = r.l2_error[k];
          extra[output_key(k, "max_error")]     = r.max_error[k];
        }
      stepper.save_checkpoint(ctx.output_dir(), extra,
                              {{"parameters.txt", scene_checkpoint::as_lines(parameters)},
                               {"chute-startup-series.csv", scene_checkpoint::exact_text(run.series)}});
      if (ctx.is_root())
        run.series.write_csv(ctx.path("chute-startup-series.csv"));
    }

    /// The FE profile at output time `run.next_output` against the reference:
    /// surface, L2 (trapezoidal rule on the reference nodes) and max errors
    /// relative to `scale`.
    void ChuteStartupScene::record_output(continuum::StokesProblem<2> &problem, const Reference &ref, double scale,
                                          Transient &run) const
    {
      const double               h = setup.depth;
      const io::Table            profile =
        problem.line_profile(dealii::Point<2>(0, 0), dealii::Point<2>(0, h), ref.z.size());
      const std::vector<double>  u  = profile.column("u_x_m_per_s");
      const std::vector<double> &ue = ref.u[run.next_output];
      const analysis::ProfileDifference e = analysis::profile_difference(u, ue, ref.z[1] - ref.z[0], h);
      RunResult &r = run.r;
      r.profiles.resize(run.next_output + 1);
      r.profiles[run.next_output] = u;
      r.surface_fe.push_back(u.back());
      r.surface_error.push_back(std::abs(u.back() - ue.back()) / scale);
      r.l2_error.push_back(e.rms / scale);
      r.max_error.push_back(e.max / scale);
      ++run.next_output;
    }

    RunResult ChuteStartupScene::run_transient(RunContext &ctx, const continuum::TimeSteppingParameters &s,
                                               const Reference &ref, double scale, bool main_run) const
    {
      auto problem = continuum::make_chute_problem(ctx.comm(), setup, law, settings);
      continuum::TimeStepper<2> stepper(*problem, s);
      Transient                 run;
      RunResult                &r = run.r;
      r.time_step               = s.initial_time_step;
      if (main_run && s.resume)
        resume(ctx, stepper, run);
      else
        stepper.start_from_rest();

      const double h = setup.depth;
      const auto   surface_velocity = [&] {
        const io::Table top = problem->line_profile(dealii::Point<2>(0, h), dealii::Point<2>(0, h), 2);
        return top.at(0, top.column_index("u_x_m_per_s"));
      };
      run.start = std::chrono::steady_clock::now();
      Progress   progress("chute_startup", s.end_time, main_run && ctx.is_root());
      const bool write_fields = main_run && field_interval > 0;
      if (write_fields && stepper.step_number() == 0)
        problem->output_results(ctx.output_dir(), "chute-startup", run.field_cycle++, stepper.time());
      while (run.next_output < ref.times.size())
        {
          const double                t_stop = ref.times[run.next_output];
          const continuum::StepReport st     = stepper.step(t_stop);
          r.nonlinear += st.nonlinear_iterations;
          r.linear += st.linear_iterations;
          r.rejected += st.rejected_attempts;
          ++r.steps;
          if (main_run)
            run.series.add_row({double(st.step), st.time, st.time_step,
                                std::isfinite(st.cfl_time_step) ? st.cfl_time_step : 0.0,
                                double(st.nonlinear_iterations), double(st.linear_iterations),
                                double(st.rejected_attempts), st.final_residual, st.wall_time, surface_velocity()});
          if (st.time == t_stop)
            record_output(*problem, ref, scale, run);
          const bool last = run.next_output == ref.times.size();
          if (write_fields && (st.step % field_interval == 0 || last))
            problem->output_results(ctx.output_dir(), "chute-startup", run.field_cycle++, stepper.time());
          const bool checkpoint_due = main_run && s.checkpoint_interval > 0 && st.step % s.checkpoint_interval == 0;
          if (checkpoint_due)
            save(ctx, stepper, run);
          // A stop request (SIGINT/SIGTERM) ends the run here, after a
          // checkpoint of this step; all ranks agree on it first.
          int stop = interrupt_signal();
          MPI_Allreduce(MPI_IN_PLACE, &stop, 1, MPI_INT, MPI_MAX, ctx.comm());
          if (stop != 0)
            {
              if (main_run && s.checkpoint_interval > 0 && !checkpoint_due)
                save(ctx, stepper, run);
              throw Interrupted(stop);
            }
          if (main_run)
            {
              std::ostringstream detail;
              detail << "t = " << st.time << " s, dt = " << st.time_step << " s, " << st.nonlinear_iterations
                     << " nonlinear / " << st.linear_iterations << " linear";
              progress.update(st.time, detail.str());
            }
        }
      r.wall_time = run.wall_time();
      if (main_run)
        {
          progress.finish();
          if (ctx.is_root())
            run.series.write_csv(ctx.path("chute-startup-series.csv"));
        }
      return r;
    }

    void ChuteStartupScene::run(RunContext &ctx)
    {
      if (stepping.resume)
        check_checkpoint(ctx); // before anything is computed or written
      io::Json &summary = ctx.summary();
      summary["pressure_model"] = "solution pressure, no lithostatic split, floored at Minimum pressure";
      summary["time_scheme"]    = continuum::to_string(stepping.scheme);
      const Reference ref = compute_reference(ctx);
      summary["reference_wall_time_s"] = ref.wall_time;
      summary["reference_arkode_steps"] = static_cast<unsigned long>(ref.statistics.steps);

      // Errors are relative to one velocity scale: the steady Bagnold surface
      // velocity when it exists, else the largest reference surface velocity.
      double scale = 0;
      for (const auto &u : ref.u)
        scale = std::max(scale, std::abs(u.back()));
      if (mu_of_i)
        {
          const double tan_theta = std::tan(setup.angle);
          if (tan_theta > mu_of_i->mu_s && tan_theta < mu_of_i->mu_2)
            {
              const continuum::BagnoldProfile bagnold(
                *mu_of_i, setup.geometry());
              scale = bagnold.surface_velocity();
              summary["surface_velocity_bagnold_m_per_s"] = scale;
            }
        }
      if (!(scale > 0))
        throw NumericalFailure("chute_startup: the reference stays at rest, no velocity scale for the errors");
      summary["error_velocity_scale_m_per_s"] = scale;

      if (study_steps.empty())
        {
          const RunResult r = run_transient(ctx, stepping, ref, scale, true);
          write_comparison(ctx, ref, r);
          return;
        }
      std::vector<RunResult> runs;
      for (const double dt : study_steps)
        {
          continuum::TimeSteppingParameters s = stepping;
          s.adaptive            = false;
          s.initial_time_step   = dt;
          s.minimum_time_step   = std::min(s.minimum_time_step, dt);
          s.maximum_time_step   = std::max(s.maximum_time_step, dt);
          s.checkpoint_interval = 0;
          runs.push_back(run_transient(ctx, s, ref, scale, false));
          const RunResult &r = runs.back();
          ctx.log() << "chute_startup: dt = " << dt << " s: " << r.steps << " steps, " << r.nonlinear
                    << " nonlinear / " << r.linear << " linear iterations, " << r.rejected
                    << " rejected, max surface error " << *std::max_element(r.surface_error.begin(), r.surface_error.end())
                    << ", " << r.wall_time << " s\n";
        }
      write_study(ctx, runs, scale);
    }

    void ChuteStartupScene::write_comparison(RunContext &ctx, const Reference &ref, const RunResult &r) const
    {
      io::Json &summary = ctx.summary();
      io::Table table({"time_s", "surface_velocity_fe_m_per_s", "surface_velocity_reference_m_per_s",
                       "surface_error_relative", "profile_error_l2_relative", "profile_error_max_relative"});
      std::vector<double> t, ufe, uref;
      double              max_surface = 0, max_l2 = 0, max_max = 0;
      // All output times, a resumed run's too (it carries the comparisons
      // made before its checkpoint).
      for (std::size_t k = 0; k < r.surface_fe.size(); ++k)
        {
          table.add_row({ref.times[k], r.surface_fe[k], ref.u[k].back(), r.surface_error[k], r.l2_error[k],
                         r.max_error[k]});
          t.push_back(ref.times[k]);
          ufe.push_back(r.surface_fe[k]);
          uref.push_back(ref.u[k].back());
          max_surface = std::max(max_surface, r.surface_error[k]);
          max_l2      = std::max(max_l2, r.l2_error[k]);
          max_max     = std::max(max_max, r.max_error[k]);
        }
      summary["steps"]                      = r.steps;
      summary["nonlinear_iterations"]       = r.nonlinear;
      summary["linear_iterations"]          = r.linear;
      summary["rejected_attempts"]          = r.rejected;
      summary["transient_wall_time_s"]      = r.wall_time;
      summary["surface_error_max_relative"] = max_surface;
      summary["profile_error_l2_max_relative"]  = max_l2;
      summary["profile_error_max_max_relative"] = max_max;
      if (!ufe.empty())
        {
          summary["final_time_s"]                    = t.back();
          summary["final_surface_velocity_fe_m_per_s"]  = ufe.back();
          summary["final_surface_velocity_reference_m_per_s"] = uref.back();
        }
      ctx.log() << "chute_startup: " << r.steps << " steps, " << r.nonlinear << " nonlinear / " << r.linear
                << " linear iterations, " << r.rejected << " rejected attempts, " << r.wall_time
                << " s; max relative errors: surface " << max_surface << ", profile L2 " << max_l2 << ", max "
                << max_max << "\n";
      if (!ctx.is_root())
        return;
      table.write_csv(ctx.path("chute-startup-errors.csv"));
      io::Plot plot("Chute start-up from rest: surface velocity", "t [s]", "u(h, t) [m/s]");
      std::vector<double> tr, ur{0.0};
      tr.push_back(0.0);
      for (std::size_t j = 0; j < ref.times.size(); ++j)
        tr.push_back(ref.times[j]), ur.push_back(ref.u[j].back());
      plot.add({"1D reference (ARKode, " + std::to_string(reference_cells) + " cells)", tr, ur, "-"});
      plot.add({"finite elements (BDF2)", t, ufe, "o"});
      plot.write_png(ctx.path("chute-startup-surface.png"));
      io::Plot err("Chute start-up: error against the 1D reference", "t [s]", "relative error [-]");
      err.add({"surface", t, table.column("surface_error_relative"), "o-"})
        .add({"profile L2", t, table.column("profile_error_l2_relative"), "s-"})
        .log_y();
      err.write_png(ctx.path("chute-startup-errors.png"));
    }

    void ChuteStartupScene::write_study(RunContext &ctx, const std::vector<RunResult> &runs, double scale) const
    {
      // Self-convergence: d_k = max over output times of the max-norm
      // difference of the profiles of runs k and k+1 (Δt and Δt/2). With
      // e ≈ C Δt^p, d_k ≈ C Δt_k^p (1 − 2^−p), so log2(d_{k−1}/d_k) → p
      // independently of the spatial error, which both runs share.
      io::Table table({"time_step_s", "steps", "error_surface_max_relative", "error_l2_max_relative",
                       "difference_to_next_relative", "observed_order", "wall_time_s", "nonlinear_iterations",
                       "linear_iterations", "rejected_attempts"});
      std::vector<double> dts, err, diff, wall, dts_diff;
      double              last_order = 0;
      std::vector<double> differences(runs.size(), 0.0);
      for (std::size_t k = 0; k + 1 < runs.size(); ++k)
        for (std::size_t j = 0; j < runs[k].profiles.size(); ++j)
          for (std::size_t i = 0; i < runs[k].profiles[j].size(); ++i)
            differences[k] =
              std::max(differences[k], std::abs(runs[k].profiles[j][i] - runs[k + 1].profiles[j][i]) / scale);
      // The last run has no successor to differ from: its order stays 0.
      std::vector<double> steps_with_next;
      for (std::size_t k = 0; k + 1 < runs.size(); ++k)
        steps_with_next.push_back(runs[k].time_step);
      std::vector<double> orders = analysis::observed_orders(
        steps_with_next, std::vector<double>(differences.begin(), differences.begin() + long(steps_with_next.size())));
      orders.resize(runs.size(), 0.0);
      for (std::size_t k = 0; k < runs.size(); ++k)
        {
          const RunResult &r     = runs[k];
          const double     e     = *std::max_element(r.surface_error.begin(), r.surface_error.end());
          const double     l2    = *std::max_element(r.l2_error.begin(), r.l2_error.end());
          const double     order = orders[k];
          if (order != 0.0)
            last_order = order;
          table.add_row({r.time_step, double(r.steps), e, l2, differences[k], order, r.wall_time,
                         double(r.nonlinear), double(r.linear), double(r.rejected)});
          dts.push_back(r.time_step);
          err.push_back(e);
          wall.push_back(r.wall_time);
          if (k + 1 < runs.size())
            dts_diff.push_back(r.time_step), diff.push_back(differences[k]);
        }
      io::Json &summary = ctx.summary();
      summary["observed_order_time"] = last_order;
      summary["error_surface_max_relative_finest"] = err.back();
      if (!diff.empty())
        summary["difference_finest_pair_relative"] = diff.back();
      ctx.log() << "chute_startup: observed order in dt (self-convergence, last pair) " << last_order << "\n";
      if (!ctx.is_root())
        return;
      table.write_csv(ctx.path("chute-startup-convergence.csv"));
      io::Plot plot("Chute start-up: time accuracy", "time step [s]", "relative error [-]");
      plot.add({"max surface error vs 1D reference", dts, err, "o-"});
      if (!diff.empty())
        plot.add({"max |u(dt) - u(dt/2)|", dts_diff, diff, "s-"});
      plot.log_x().log_y();
      plot.write_png(ctx.path("chute-startup-convergence.png"));
      io::Plot walltime("Chute start-up: error against wall time", "wall time [s]", "relative error [-]");
      walltime.add({"max surface error vs 1D reference", wall, err, "o-"}).log_x().log_y();
      walltime.write_png(ctx.path("chute-startup-convergence-walltime.png"));
    }
  } // namespace

  std::unique_ptr<Scene> make_chute_startup_scene()
  {
    return std::make_unique<ChuteStartupScene>();
  }
} // namespace granular
