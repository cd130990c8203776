// Scene `chute_ill_posedness`: the refinement test for the ill-posedness of
// the incompressible μ(I) equations (Barker, Schaeffer, Bohorquez & Gray
// 2015, JFM 779). A steady Bagnold chute flow at a slope whose inertial
// number lies where the plain law is ill posed (I < I_1^N, C(I) > 0,
// docs/theory/rheology.md §2.1) is perturbed by one smooth,
// divergence-free mode of the same amplitude on every mesh and integrated
// in time (TimeStepper, inertia on) on a sequence of meshes with Δt ∝ h.
//
// An ill-posed law has growth rates without bound as the wavenumber grows,
// so each refinement adds faster-growing modes (seeded by round-off and by
// the discretisation) and the perturbation at the end time grows with the
// mesh instead of converging. The partially regularised law (barker-gray)
// is well posed at the same slope: the perturbation decays and the
// solutions at the end time converge as the mesh is refined.
//
// Per law and mesh: the perturbation amplitude A(t) = max|u_h − u_B|/u_B(h)
// against the law's own Bagnold profile u_B, its growth rate (least-squares
// slope of ln A over the second half), and the difference of the final
// velocity to the next finer mesh on a fixed set of points.
#include "continuum_solver_parameters.h"

#include <granular/analysis/linear_fit.h>
#include <granular/analysis/series_statistics.h>
#include <granular/continuum/chute_problem.h>
#include <granular/continuum/time_stepper.h>
#include <granular/core/errors.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/mu_of_i.h>
#include <granular/rheology/rheology_factory.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    /// One transient run: one law on one mesh.
    struct Run
    {
      std::string         law;
      unsigned int        cells     = 0; ///< across the depth
      unsigned long       dofs      = 0;
      double              time_step = 0;
      std::vector<double> times, amplitude; ///< A(t) after each accepted step
      std::vector<double> samples;          ///< u_x at the comparison points at the end (or blow-up)
      double              final_time = 0, final_amplitude = 0, growth_rate = 0;
      bool                blew_up = false;
      std::string         failure;
      double              wall_time = 0;
      unsigned long       steps = 0, nonlinear = 0, linear = 0;
    };

    class ChuteIllPosednessScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      continuum::ChuteSetup                        setup;
      continuum::StokesParameters                    settings;
      continuum::TimeSteppingParameters              stepping;
      rheology::MuOfIParameters                    mu_of_i;
      rheology::Regularization                     base_regularization;
      std::vector<rheology::RegularizationType>    laws;
      std::vector<unsigned int>                    cells;
      double                                       box_depths = 4;
      double                                       aspect_ratio = 4;
      double                                       amplitude  = 1e-2;
      double                                       blow_up    = 0.05;
      unsigned int                                 sample_points = 33;

      /// The μ(I) law of subsection Rheology with the regularisation `type`.
      std::shared_ptr<const rheology::MuOfI> law_for(rheology::RegularizationType type) const;
      Run  run_one(RunContext &ctx, rheology::RegularizationType type, unsigned int n, Progress &progress,
                   double work_done) const;
      void write_results(RunContext &ctx, const std::vector<Run> &runs) const;
    };

    void ChuteIllPosednessScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection("Chute ill-posedness");
      continuum::ChuteSetup::declare_parameters(prm);
      prm.declare_entry("Mesh sequence", "4, 8, 16", Patterns::List(Patterns::Integer(1, 1024), 2, 8),
                        "[-] Cells across the depth of each mesh (square cells; the time step is "
                        "Time stepping/Initial time step on the first mesh and scales with the cell "
                        "size). Replaces Cells across depth.");
      prm.declare_entry("Box length", "4", Patterns::Double(0.01, 1000),
                        "[depths] Length of the periodic box along the slope, and wavelength of the "
                        "initial perturbation. The fastest ill-posed modes have wavevectors within "
                        "about 10 deg of the bed normal (docs/theory/rheology.md), so they need a box "
                        "several depths long to fit.");
      prm.declare_entry("Cell aspect ratio", "4", Patterns::Double(0.01, 100),
                        "[-] Cell length along the slope over cell height; the cells along the slope "
                        "are Box length x cells across depth / this (rounded, at least 1). Replaces "
                        "Cells along slope.");
      prm.declare_entry("Laws", "bercovier-engelman, barker-gray",
                        Patterns::List(Patterns::Selection("bercovier-engelman|papanastasiou|viscosity cap|barker-gray"),
                                       1, 4),
                        "[-] Regularisations of the mu(I) law of subsection Rheology to compare (each "
                        "with the Rheology entries epsilon, eta_max, alpha). The first three leave the "
                        "law ill posed below I_1^N; barker-gray makes it well posed there.");
      prm.declare_entry("Perturbation amplitude", "0.01", Patterns::Double(0, 1),
                        "[-] delta: the initial state is the law's Bagnold profile plus the stream "
                        "function delta u_B(h) z^2/(2h) sin(2 pi x/L), whose velocity is at most delta "
                        "u_B(h), zero at the base.");
      prm.declare_entry("Blow-up amplitude", "0.05", Patterns::Double(1e-6, 1e6),
                        "[-] A run stops (and is reported as blown up) once max|u - u_B|/u_B(h) "
                        "exceeds this (default: 5 times the default perturbation), or when its time "
                        "step collapses (Time stepping/Minimum time step).");
      prm.declare_entry("Comparison points", "33", Patterns::Integer(2, 10000),
                        "[-] Points along the surface and along the mid-depth line where the final "
                        "velocities of successive meshes are compared.");
      prm.leave_subsection();
      scenes::declare_continuum_solver_parameters(prm, scenes::Stepping::transient);
    }

    void ChuteIllPosednessScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Chute ill-posedness");
      setup.parse_parameters(prm, "Chute ill-posedness");
      for (const int n : dealii::Utilities::string_to_int(dealii::Utilities::split_string_list(prm.get("Mesh sequence"))))
        cells.push_back(static_cast<unsigned int>(n));
      for (std::size_t k = 1; k < cells.size(); ++k)
        if (cells[k] <= cells[k - 1])
          throw InputError("Chute ill-posedness/Mesh sequence: must increase, got " + prm.get("Mesh sequence"));
      if (!setup.mesh_file.empty())
        throw InputError("Chute ill-posedness/Mesh file: not used by this scene (uniform meshes of the "
                         "Mesh sequence); leave it empty");
      box_depths    = prm.get_double("Box length");
      aspect_ratio  = prm.get_double("Cell aspect ratio");
      for (const std::string &name : dealii::Utilities::split_string_list(prm.get("Laws")))
        laws.push_back(rheology::regularization_from_string(name));
      amplitude     = prm.get_double("Perturbation amplitude");
      blow_up       = prm.get_double("Blow-up amplitude");
      sample_points = prm.get_integer("Comparison points");
      prm.leave_subsection();
      settings.parse_parameters(prm);
      stepping.parse_parameters(prm);
      if (stepping.resume || stepping.checkpoint_interval > 0)
        throw InputError("Time stepping/Checkpoint interval and Resume from checkpoint: not available in "
                         "chute_ill_posedness (each run is short); set them to 0 / false");
      // The constants only: the laws compared are built from them (law_for).
      const rheology::RheologyParameters rh = rheology::parse_rheology_parameters(prm);
      if (rh.law_name != "mu(I)")
        throw InputError("Rheology/Law: chute_ill_posedness needs mu(I), got " + rh.law_name);
      mu_of_i             = *rh.mu_of_i;
      base_regularization = *rh.regularization;
      setup.set_grains(mu_of_i.grain_density, mu_of_i.grain_diameter);
      // Every law must have a steady flowing state at this slope.
      for (const auto type : laws)
        {
          const continuum::BagnoldProfile bagnold(*law_for(type), setup.geometry());
          if (!bagnold.flowing())
            throw InputError("Chute ill-posedness/Inclination: no steady flow for " + rheology::to_string(type) +
                             " at " + std::to_string(setup.angle * 180 / M_PI) + " deg");
        }
    }

    std::shared_ptr<const rheology::MuOfI> ChuteIllPosednessScene::law_for(rheology::RegularizationType type) const
    {
      rheology::Regularization reg = base_regularization;
      reg.type                     = type;
      return std::make_shared<const rheology::MuOfI>(mu_of_i, reg);
    }

    Run ChuteIllPosednessScene::run_one(RunContext &ctx, rheology::RegularizationType type, unsigned int n,
                                        Progress &progress, double work_done) const
    {
      const auto                     law = law_for(type);
      const continuum::BagnoldProfile bagnold(*law, setup.geometry());
      const double                   us = bagnold.surface_velocity();

      continuum::ChuteSetup s = setup;
      s.cells_across_depth    = n;
      s.cells_along_slope     = std::max(1u, static_cast<unsigned int>(std::lround(n * box_depths / aspect_ratio)));
      s.box_length            = box_depths * s.depth;
      const double h = s.depth, L = s.length(), k = 2 * M_PI / L;
      auto problem = continuum::make_chute_problem(ctx.comm(), s, law, settings);

      continuum::TimeSteppingParameters ts = stepping;
      ts.initial_time_step = stepping.initial_time_step * cells.front() / n;
      ts.minimum_time_step = std::min(ts.minimum_time_step, ts.initial_time_step);
      ts.maximum_time_step = std::max(ts.maximum_time_step, ts.initial_time_step);
      continuum::TimeStepper<2> stepper(*problem, ts);

      using Vector = dealii::Tensor<1, 2>;
      const auto steady = [&](const dealii::Point<2> &x) {
        Vector v;
        v[0] = bagnold.velocity(std::clamp(x[1], 0.0, h));
        return v;
      };
      // ψ = δ u_s z²/(2h) sin(kx): u = δ u_s (z/h) sin(kx), w = −δ u_s k z²/(2h) cos(kx).
      stepper.start_from([&](const dealii::Point<2> &x) {
        Vector v = steady(x);
        const double z = x[1];
        v[0] += amplitude * us * (z / h) * std::sin(k * x[0]);
        v[1] -= amplitude * us * k * z * z / (2 * h) * std::cos(k * x[0]);
        return v;
      });

      Run r;
      r.law       = rheology::to_string(type);
      r.cells     = n;
      r.dofs      = problem->n_dofs();
      r.time_step = ts.initial_time_step;
      const auto start = std::chrono::steady_clock::now();
      r.times.push_back(0.0);
      r.amplitude.push_back(problem->velocity_error(steady).max / us);
      try
        {
          while (!stepper.finished())
            {
              const continuum::StepReport st = stepper.step(ts.end_time);
              ++r.steps;
              r.nonlinear += st.nonlinear_iterations;
              r.linear += st.linear_iterations;
              const double a = problem->velocity_error(steady).max / us;
              r.times.push_back(st.time);
              r.amplitude.push_back(a);
              std::ostringstream detail;
              detail << r.law << ", " << n << " cells: t = " << st.time << " s, A = " << a;
              progress.update(work_done + st.time / ts.end_time, detail.str());
              if (!std::isfinite(a) || a > blow_up)
                {
                  r.blew_up = true;
                  r.failure = "amplitude above the blow-up threshold";
                  break;
                }
            }
        }
      catch (const NumericalFailure &e)
        {
          // The point of the test: an ill-posed run may lose the step size.
          r.blew_up = true;
          r.failure = e.what();
        }
      r.wall_time       = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      r.final_time      = r.times.back();
      r.final_amplitude = r.amplitude.back();

      // Growth rate: least-squares slope of ln A over the second half of the run.
      std::vector<double> t_fit, ln_a;
      for (std::size_t i = 0; i < r.times.size(); ++i)
        if (r.times[i] >= 0.5 * r.final_time && r.amplitude[i] > 0 && std::isfinite(r.amplitude[i]))
          {
            t_fit.push_back(r.times[i]);
            ln_a.push_back(std::log(r.amplitude[i]));
          }
      if (t_fit.size() >= 2 && t_fit.front() != t_fit.back())
        r.growth_rate = analysis::fit_line(t_fit, ln_a).slope;

      // u_x along the surface and the mid-depth line, for the mesh-to-mesh differences.
      for (const double y : {h, 0.5 * h})
        {
          const io::Table line = problem->line_profile(dealii::Point<2>(0, y), dealii::Point<2>(L, y), sample_points);
          for (const double u : line.column("u_x_m_per_s"))
            r.samples.push_back(u / us);
        }
      problem->output_results(ctx.output_dir(), "chute-ill-posedness-" + r.law + "-" + std::to_string(n), 0);
      ctx.log() << "chute_ill_posedness: " << r.law << ", " << n << " cells (" << r.dofs << " DoFs, dt "
                << r.time_step << " s): " << r.steps << " steps to t = " << r.final_time << " s, A = "
                << r.final_amplitude << ", growth rate " << r.growth_rate << " 1/s"
                << (r.blew_up ? " - BLOWN UP (" + r.failure.substr(0, r.failure.find('\n')) + ")" : "") << ", "
                << r.wall_time << " s\n";
      return r;
    }

    void ChuteIllPosednessScene::run(RunContext &ctx)
    {
      io::Json &summary = ctx.summary();
      summary["inclination_deg"] = setup.angle * 180 / M_PI;
      {
        const auto   bg = law_for(rheology::RegularizationType::barker_gray);
        const double I  = continuum::BagnoldProfile(mu_of_i, setup.geometry()).inertial_number();
        summary["inertial_number_plain"]          = I;
        summary["barker_gray_threshold_I1"]       = bg->barker_gray_threshold();
        summary["well_posedness_indicator_plain"] =
          rheology::well_posedness_indicator(mu_of_i.friction(I), I * mu_of_i.friction_derivative(I));
        ctx.log() << "chute_ill_posedness: plain mu(I) at I = " << I << " (I_1^N = " << bg->barker_gray_threshold()
                  << "): C(I) = " << summary["well_posedness_indicator_plain"].as_number()
                  << (summary["well_posedness_indicator_plain"].as_number() > 0 ? " > 0, ill posed\n" : " < 0, well posed\n");
      }
      std::vector<Run> runs;
      Progress         progress("chute_ill_posedness", double(laws.size() * cells.size()), ctx.is_root());
      for (const auto type : laws)
        for (const unsigned int n : cells)
          runs.push_back(run_one(ctx, type, n, progress, double(runs.size())));
      progress.finish();
      write_results(ctx, runs);
    }

    void ChuteIllPosednessScene::write_results(RunContext &ctx, const std::vector<Run> &runs) const
    {
      io::Table table({"law", "cells_across_depth", "dofs", "time_step_s", "final_time_s", "final_amplitude",
                       "growth_rate_per_s", "difference_to_next_finer", "blown_up", "steps", "nonlinear_iterations",
                       "linear_iterations", "wall_time_s"});
      io::Json &summary = ctx.summary();
      io::Plot  history("mu(I) chute, perturbation A(t) = max|u - u_B|/u_B(h)", "t [s]", "A [-]");
      std::ostringstream title;
      title << "Perturbation at the end (runs stop once A > " << blow_up << ": blown up)";
      io::Plot refinement(title.str(), "cells across depth", "A at the end [-]");
      // The smoothings leave the law plain at the flow's shear rates; say so in the legends.
      const auto label = [](const std::string &law) {
        return law == "barker-gray" ? law : law + " (plain mu(I))";
      };
      for (std::size_t i = 0; i < runs.size(); ++i)
        {
          const Run &r = runs[i];
          const bool has_next = i + 1 < runs.size() && runs[i + 1].law == r.law;
          const double diff = has_next ? analysis::profile_difference(r.samples, runs[i + 1].samples, 1, 1).max : 0;
          table.add_row({double(i / cells.size()), double(r.cells), double(r.dofs), r.time_step, r.final_time,
                         r.final_amplitude, r.growth_rate, has_next ? diff : std::nan(""), r.blew_up ? 1.0 : 0.0,
                         double(r.steps), double(r.nonlinear), double(r.linear), r.wall_time});
          history.add({label(r.law) + ", " + std::to_string(r.cells) + " cells", r.times, r.amplitude,
                       r.law == "barker-gray" ? "--" : "-"});

          if (i % cells.size() == 0)
            summary[r.law] = io::Json::object();
          io::Json &entry = summary[r.law];
          for (const char *key : {"cells", "final_amplitude", "final_time_s", "growth_rate_per_s", "blown_up",
                                  "difference_to_next_finer", "wall_time_s"})
            if (!entry.contains(key))
              entry[key] = io::Json::array();
          entry["cells"].push_back(double(r.cells));
          entry["final_amplitude"].push_back(r.final_amplitude);
          entry["final_time_s"].push_back(r.final_time);
          entry["growth_rate_per_s"].push_back(r.growth_rate);
          entry["blown_up"].push_back(r.blew_up);
          entry["wall_time_s"].push_back(r.wall_time);
          if (has_next)
            entry["difference_to_next_finer"].push_back(diff);
          else
            {
              // Last mesh of this law: the verdicts, also as flat key figures
              // (<law>_...) for scripts and the tests.
              const std::size_t first = i + 1 - cells.size();
              std::string       key   = r.law;
              std::replace_if(key.begin(), key.end(), [](char c) { return c == ' ' || c == '-'; }, '_');
              const double ratio = r.final_amplitude / runs[first].final_amplitude;
              const auto   blown = std::count_if(runs.begin() + first, runs.begin() + i + 1,
                                                 [](const Run &x) { return x.blew_up; });
              summary[key + "_amplitude_ratio_finest_to_coarsest"] = ratio;
              summary[key + "_growth_rate_finest_per_s"]           = r.growth_rate;
              summary[key + "_growth_rate_coarsest_per_s"]         = runs[first].growth_rate;
              summary[key + "_blown_up_runs"]                      = static_cast<unsigned long>(blown);
              std::vector<double> cx, ay;
              for (std::size_t j = first; j <= i; ++j)
                cx.push_back(runs[j].cells), ay.push_back(runs[j].final_amplitude);
              refinement.add({label(r.law), cx, ay, "o-"});
            }
        }
      // Law names as a legend for the numeric law column.
      io::Json names = io::Json::array();
      for (std::size_t k = 0; k < runs.size(); k += cells.size())
        names.push_back(runs[k].law);
      summary["laws"] = names;
      if (!ctx.is_root())
        return;
      table.write_csv(ctx.path("chute-ill-posedness.csv"));
      io::Table series({"law", "cells_across_depth", "time_s", "amplitude"});
      for (std::size_t i = 0; i < runs.size(); ++i)
        for (std::size_t j = 0; j < runs[i].times.size(); ++j)
          series.add_row({double(i / cells.size()), double(runs[i].cells), runs[i].times[j], runs[i].amplitude[j]});
      series.write_csv(ctx.path("chute-ill-posedness-series.csv"));
      history.log_y();
      history.write_png(ctx.path("chute-ill-posedness-amplitude.png"));
      refinement.log_x().log_y();
      refinement.write_png(ctx.path("chute-ill-posedness-refinement.png"));
    }
  } // namespace

  std::unique_ptr<Scene> make_chute_ill_posedness_scene()
  {
    return std::make_unique<ChuteIllPosednessScene>();
  }
} // namespace granular
