// Scene `chute_flow`: steady dense granular flow of depth h down an incline
// θ, solved with the continuum Stokes solver (μ(I) or any other law of the
// Rheology subsection) and compared with the Bagnold profile
//
//   u(z) = (2/3) I(θ) sqrt(φ g cosθ) h^{3/2}/d [1 − (1 − z/h)^{3/2}],
//   I(θ) = I_0 (tanθ − μ_s)/(μ_2 − tanθ)
//
// (GDR MiDi 2004; Jop, Forterre & Pouliquen 2006; rheology/exact_solutions.h).
// With "Number of meshes" > 1 it is a refinement study: the cell count
// doubles from mesh to mesh and chute-convergence.csv/.png give h, DoFs,
// errors, observed orders, wall time and iteration counts. tanθ ≥ μ_2 has
// no steady solution: NumericalFailure before any solve (exit 3).
#include "continuum_solver_parameters.h"

#include <granular/analysis/convergence.h>
#include <granular/continuum/chute_problem.h>
#include <granular/core/errors.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/rheology_factory.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <optional>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    class ChuteFlowScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      continuum::ChuteSetup                   setup;
      continuum::StokesParameters               settings;
      std::shared_ptr<rheology::ViscosityLaw> law;
      std::optional<rheology::MuOfIParameters> mu_of_i; ///< set when Law = mu(I)
      unsigned int n_meshes = 1, profile_points = 41;
      bool         write_fields = true;

      struct MeshResult
      {
        double h = 0, l2 = 0, max = 0, wall = 0;
        unsigned long dofs = 0;
        continuum::SolveReport report;
      };
      void write_profile(RunContext &ctx, const continuum::StokesProblem<2> &problem,
                         const continuum::BagnoldProfile *exact) const;
      void write_study(RunContext &ctx, const std::vector<MeshResult> &results) const;
    };

    void ChuteFlowScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection("Chute flow");
      continuum::ChuteSetup::declare_parameters(prm);
      prm.declare_entry("Number of meshes", "1", Patterns::Integer(1, 8),
                        "[-] > 1: refinement study, doubling the cells each time (with a Mesh file: "
                        "refining it once more each time).");
      prm.declare_entry("Profile points", "41", Patterns::Integer(2, 100000),
                        "[-] Points of the depth profile written to chute-profile.csv.");
      prm.declare_entry("Write fields", "true", Patterns::Bool(),
                        "[-] Write chute.pvd/.pvtu (finest mesh) for ParaView.");
      prm.leave_subsection();
      scenes::declare_continuum_solver_parameters(prm, scenes::Stepping::steady);
    }

    void ChuteFlowScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Chute flow");
      setup.parse_parameters(prm, "Chute flow");
      n_meshes                 = prm.get_integer("Number of meshes");
      profile_points           = prm.get_integer("Profile points");
      write_fields             = prm.get_bool("Write fields");
      prm.leave_subsection();
      settings.parse_parameters(prm);
      const rheology::Rheology rh = rheology::create_rheology(prm);
      law                         = rh.law;
      mu_of_i                     = rh.parameters.mu_of_i;
      if (mu_of_i)
        setup.set_grains(mu_of_i->grain_density, mu_of_i->grain_diameter);
    }

    void ChuteFlowScene::run(RunContext &ctx)
    {
      // The exact profile exists for μ(I) only; it throws NumericalFailure
      // for tanθ ≥ μ_2 (no steady state) before any solve.
      std::optional<continuum::BagnoldProfile> exact;
      if (mu_of_i)
        exact.emplace(*mu_of_i, setup.geometry());
      io::Json &summary = ctx.summary();
      summary["pressure_model"] = "solution pressure, no lithostatic split, floored at Minimum pressure";
      if (exact)
        {
          summary["inertial_number_exact"]     = exact->inertial_number();
          summary["surface_velocity_exact_m_per_s"] = exact->surface_velocity();
        }

      std::vector<MeshResult>                     results;
      std::unique_ptr<continuum::StokesProblem<2>> problem;
      const unsigned int                          first_cells = setup.cells_across_depth;
      for (unsigned int m = 0; m < n_meshes; ++m)
        {
          continuum::ChuteSetup s = setup;
          if (s.mesh_file.empty())
            s.cells_across_depth = first_cells << m; // square cells: the box shrinks
          else
            s.global_refinements = m;
          problem = continuum::make_chute_problem(ctx.comm(), s, law, settings);
          MeshResult r;
          r.report = problem->run();
          r.h      = problem->min_cell_size();
          r.dofs   = problem->n_dofs();
          r.wall   = r.report.wall_time;
          if (exact && exact->flowing())
            {
              const auto e = problem->velocity_error([&](const dealii::Point<2> &x) {
                return dealii::Tensor<1, 2>({exact->velocity(x[1]), 0.0});
              });
              r.l2  = e.l2 / (std::sqrt(s.length() * s.depth) * exact->surface_velocity());
              r.max = e.max / exact->surface_velocity();
            }
          ctx.log() << "chute_flow: smallest cell " << r.h << " m, " << r.dofs << " DoFs, "
                    << r.report.nonlinear_iterations << " nonlinear / " << r.report.linear_iterations
                    << " linear iterations, " << r.wall << " s";
          if (exact && exact->flowing())
            ctx.log() << ", relative errors L2 " << r.l2 << " max " << r.max << "\n";
          else
            ctx.log() << (exact ? " (tan θ <= μ_s: the exact state is static; any motion is "
                                  "regularisation creep)\n" :
                                  " (no exact solution for this law)\n");
          for (const auto &stage : r.report.stages)
            ctx.log() << "  stage delta = " << stage.regularization_shear_rate << " 1/s: "
                      << stage.nonlinear_iterations << " nonlinear / " << stage.linear_iterations
                      << " linear iterations, residual " << stage.initial_residual << " -> "
                      << stage.final_residual << (stage.picard_fallbacks ? " (with Picard fallbacks)" : "")
                      << "\n";
          results.push_back(r);
        }

      const MeshResult &fine = results.back();
      summary["n_dofs"]                 = fine.dofs;
      summary["nonlinear_iterations"]   = static_cast<unsigned long>(fine.report.nonlinear_iterations);
      summary["linear_iterations"]      = static_cast<unsigned long>(fine.report.linear_iterations);
      summary["solve_wall_time_s"]      = fine.wall;
      if (exact && exact->flowing())
        {
          summary["velocity_error_l2_relative"]  = fine.l2;
          summary["velocity_error_max_relative"] = fine.max;
        }
      summary["static_state_expected"] = exact && !exact->flowing();
      const io::Table top = problem->line_profile(dealii::Point<2>(0, setup.depth),
                                                  dealii::Point<2>(0, setup.depth), 2);
      summary["surface_velocity_m_per_s"] = top.at(0, top.column_index("u_x_m_per_s"));
      write_profile(ctx, *problem, exact ? &*exact : nullptr);
      if (n_meshes > 1)
        write_study(ctx, results);
      if (write_fields)
        problem->output_results(ctx.output_dir(), "chute", 0);
    }

    void ChuteFlowScene::write_profile(RunContext &ctx, const continuum::StokesProblem<2> &problem,
                                       const continuum::BagnoldProfile *exact) const
    {
      // Profile at x = 0 through the depth, with the exact columns added.
      io::Table profile = problem.line_profile(dealii::Point<2>(0, 0), dealii::Point<2>(0, setup.depth),
                                               profile_points);
      std::vector<std::string> names = profile.column_names();
      names.insert(names.end(), {"u_exact_m_per_s", "p_exact_Pa"});
      io::Table out(names);
      std::vector<double> z, u, ue;
      for (std::size_t i = 0; i < profile.n_rows(); ++i)
        {
          std::vector<double> row;
          for (std::size_t c = 0; c < profile.n_columns(); ++c)
            row.push_back(profile.at(i, c));
          const double y = profile.at(i, profile.column_index("y_m"));
          row.push_back(exact ? exact->velocity(y) : 0.0);
          row.push_back(exact ? exact->pressure(y) : 0.0);
          out.add_row(row);
          z.push_back(y / setup.depth);
          u.push_back(row[profile.column_index("u_x_m_per_s")]);
          ue.push_back(row[row.size() - 2]);
        }
      if (!ctx.is_root())
        return;
      out.write_csv(ctx.path("chute-profile.csv"));
      io::Plot plot("Steady chute flow, theta = " + std::to_string(setup.angle * 180 / M_PI).substr(0, 5) + " deg",
                    "u [m/s]", "z/h [-]");
      plot.add({"finite elements", u, z, "o"});
      if (exact)
        plot.add({"Bagnold profile", ue, z, "-"});
      plot.write_png(ctx.path("chute-profile.png"));
    }

    void ChuteFlowScene::write_study(RunContext &ctx, const std::vector<MeshResult> &results) const
    {
      io::Table table({"h_m", "n_dofs", "error_l2_relative", "error_max_relative", "order_l2", "order_max",
                       "wall_time_s", "nonlinear_iterations", "linear_iterations"});
      std::vector<double> h, wall, l2, mx;
      for (const MeshResult &r : results)
        {
          h.push_back(r.h);
          l2.push_back(r.l2);
          mx.push_back(r.max);
        }
      const std::vector<double> orders_l2 = analysis::observed_orders(h, l2), orders_mx = analysis::observed_orders(h, mx);
      for (std::size_t k = 0; k < results.size(); ++k)
        {
          const MeshResult &r    = results[k];
          const double      o_l2 = orders_l2[k], o_mx = orders_mx[k];
          table.add_row({r.h, double(r.dofs), r.l2, r.max, o_l2, o_mx, r.wall,
                         double(r.report.nonlinear_iterations), double(r.report.linear_iterations)});
          wall.push_back(r.wall);
          if (k + 1 == results.size())
            {
              ctx.summary()["observed_order_l2"]  = o_l2;
              ctx.summary()["observed_order_max"] = o_mx;
            }
        }
      if (!ctx.is_root())
        return;
      table.write_csv(ctx.path("chute-convergence.csv"));
      io::Plot plot("Chute flow: error against wall time", "wall time [s]", "relative velocity error [-]");
      plot.add({"L2", wall, l2, "o-"}).add({"max", wall, mx, "s-"}).log_x().log_y();
      plot.write_png(ctx.path("chute-convergence.png"));
    }
  } // namespace

  std::unique_ptr<Scene> make_chute_flow_scene()
  {
    return std::make_unique<ChuteFlowScene>();
  }
} // namespace granular
