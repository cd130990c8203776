// Scene `bingham_poiseuille`: pressure-driven Bingham flow in a channel of
// width 2H (walls y = 0 and y = 2H, no slip; periodic in x), driven by a
// uniform body force G per volume that stands for the pressure gradient
// −dp/dx (the periodic pressure then has no mean gradient). The law is the
// regularised Bingham fluid of subsection Rheology (Law = bingham); the
// exact solution is the plug flow of continuum::BinghamPoiseuille
// (Bird, Dai & Yarusso 1983): plug |y − H| ≤ y_0 = τ_y/G,
// u = (G/2μ_p)(H² − (y−H)²) − (τ_y/μ_p)(H − |y−H|) outside.
//
// Study: "Number of epsilons" ε_k = ε_0 r^k (ε_0 = Rheology/Regularization
// shear rate) times "Number of meshes" (cells doubling) runs; the table
// bingham-epsilon-study.csv and the PNGs give the error against ε and
// against wall time, and summary.json the observed rate in ε on the
// finest mesh (last pair) and the mesh order at the smallest ε.
// τ_y ≥ G H (no flow, Bingham number ≥ 3) is bad input: exit 2.
#include "continuum_solver_parameters.h"

#include <granular/analysis/convergence.h>
#include <granular/continuum/boundary_conditions.h>
#include <granular/continuum/box_geometry.h>
#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/viscosity_law_material.h>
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
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    /// The phases of run(): solve once per (mesh, ε), then write_study
    /// (orders, table, summary) and write_profile (fields, the last run's
    /// profile against the plug solution).
    class BinghamPoiseuilleScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      struct Result
      {
        double eps = 0, h = 0, l2 = 0, max = 0, wall = 0;
        unsigned int cells = 0;
        unsigned long dofs = 0;
        continuum::SolveReport report;
      };

      /// The run on mesh m (cells doubled m times) at ε_k; keeps its problem.
      Result solve(RunContext &ctx, unsigned int m, std::size_t k, const continuum::BinghamPoiseuille &exact);
      void   write_study(RunContext &ctx, const std::vector<Result> &results) const;
      void   write_profile(RunContext &ctx, const continuum::BinghamPoiseuille &exact) const;

      continuum::StokesParameters settings;
      std::vector<double>                     epsilons;
      std::vector<std::shared_ptr<rheology::ViscosityLaw>> laws; ///< one per ε
      double       half_width = 0.5, gradient = 4.0, yield_stress = 0.5, plastic_viscosity = 1.0;
      double       continuation_ratio = 1e-2;
      unsigned int cells_across = 32, cells_along = 2, n_meshes = 1, profile_points = 65;
      bool         write_fields = true;
      std::string  output_format = "vtu"; ///< vtu | hdf5 | both

      std::unique_ptr<continuum::StokesProblem<2>> problem; ///< the last run's
    };

    void BinghamPoiseuilleScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection("Bingham Poiseuille");
      prm.declare_entry("Half width", "0.5", Patterns::Double(1e-9, 1e6), "[m] Channel half width H.");
      prm.declare_entry("Pressure gradient", "4", Patterns::Double(0, 1e12),
                        "[Pa/m] Driving pressure gradient G = -dp/dx, applied as a uniform body force "
                        "per volume along x; must be > 0.");
      prm.declare_entry("Cells across channel", "32", Patterns::Integer(1, 4096),
                        "[-] Cells over 2H on the first mesh (a multiple of 8 puts the default plug "
                        "edges y_0 = H/4 on mesh lines).");
      prm.declare_entry("Cells along x", "2", Patterns::Integer(1, 1024),
                        "[-] Cells along the periodic direction (square cells).");
      prm.declare_entry("Number of meshes", "1", Patterns::Integer(1, 6),
                        "[-] Meshes per epsilon, doubling the cells each time.");
      prm.declare_entry("Number of epsilons", "1", Patterns::Integer(1, 8),
                        "[-] Regularisation values eps_k = eps_0 r^k, eps_0 = Rheology/Regularization "
                        "shear rate; > 1 makes an epsilon study.");
      prm.declare_entry("Epsilon reduction factor", "0.1", Patterns::Double(1e-6, 0.999),
                        "[-] r of the epsilon sequence.");
      prm.declare_entry("Continuation ratio", "0.01", Patterns::Double(0, 1),
                        "[-] The final continuation shear rate delta of every run is this fraction "
                        "of its eps (overrides Stokes solver/Final regularization shear rate), so "
                        "that delta does not mask eps.");
      prm.declare_entry("Profile points", "65", Patterns::Integer(2, 100000),
                        "[-] Points across the channel written to bingham-profile.csv.");
      prm.declare_entry("Write fields", "true", Patterns::Bool(),
                        "[-] Write the fields of the last run for ParaView (see Output format).");
      prm.declare_entry("Output format", "vtu", Patterns::Selection("vtu|hdf5|both"),
                        "[-] vtu: bingham.pvd/.pvtu (one .vtu per rank, with viscosity, I, shear rate); "
                        "hdf5: bingham_0000.h5 written collectively by all ranks plus "
                        "bingham_0000.xdmf (velocity and pressure only); both: the two.");
      prm.leave_subsection();
      scenes::declare_continuum_solver_parameters(prm, scenes::Stepping::steady);
    }

    void BinghamPoiseuilleScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Bingham Poiseuille");
      half_width         = prm.get_double("Half width");
      gradient           = prm.get_double("Pressure gradient");
      cells_across       = prm.get_integer("Cells across channel");
      cells_along        = prm.get_integer("Cells along x");
      n_meshes           = prm.get_integer("Number of meshes");
      const unsigned int n_eps = prm.get_integer("Number of epsilons");
      const double       r     = prm.get_double("Epsilon reduction factor");
      continuation_ratio = prm.get_double("Continuation ratio");
      profile_points     = prm.get_integer("Profile points");
      write_fields       = prm.get_bool("Write fields");
      output_format      = prm.get("Output format");
      prm.leave_subsection();
      if (!(gradient > 0))
        throw InputError("Bingham Poiseuille/Pressure gradient must be > 0 [Pa/m], got " + std::to_string(gradient));
      settings.parse_parameters(prm);

      const rheology::RheologyParameters rh = rheology::parse_rheology_parameters(prm);
      if (rh.law_name != "bingham")
        throw InputError("bingham_poiseuille: Rheology/Law must be bingham, got " + rh.law_name);
      yield_stress      = rh.yield_stress_law.yield_stress;
      plastic_viscosity = rh.yield_stress_law.consistency;
      const rheology::RegularizationType reg = rh.regularization->type;
      const double                       eps0 = rh.regularization->epsilon;
      if (!(yield_stress < gradient * half_width))
        throw InputError("bingham_poiseuille: the plug fills the channel (Yield stress " +
                         std::to_string(yield_stress) + " Pa >= G H = " + std::to_string(gradient * half_width) +
                         " Pa, Bingham number >= 3): no flow, nothing to compare");
      if (n_eps > 1 && reg != rheology::RegularizationType::bercovier_engelman &&
          reg != rheology::RegularizationType::papanastasiou)
        throw InputError("bingham_poiseuille: an epsilon study needs Rheology/Regularization = "
                         "bercovier-engelman or papanastasiou, got " + rheology::to_string(reg));

      epsilons.clear();
      laws.clear();
      for (unsigned int k = 0; k < n_eps; ++k)
        {
          const double eps = eps0 * std::pow(r, k);
          if (!(eps >= 1e-14))
            throw InputError("bingham_poiseuille: eps_0 r^k falls below 1e-14 1/s");
          epsilons.push_back(eps);
          rheology::RheologyParameters p = rh;
          p.regularization->epsilon      = eps;
          p.regularization->validate();
          laws.push_back(p.create_law());
        }
    }

    void BinghamPoiseuilleScene::run(RunContext &ctx)
    {
      const continuum::BinghamPoiseuille exact(half_width, gradient, yield_stress, plastic_viscosity);
      io::Json                         &s = ctx.summary();
      s["plug_half_width_m"]          = exact.plug_half_width();
      s["bingham_number"]             = exact.bingham_number();
      s["centreline_velocity_exact_m_per_s"] = exact.velocity(0.0);
      s["flow_rate_exact_m2_per_s"]   = exact.flow_rate();

      std::vector<Result> results;
      for (unsigned int m = 0; m < n_meshes; ++m)
        for (std::size_t k = 0; k < epsilons.size(); ++k)
          results.push_back(solve(ctx, m, k, exact));
      write_study(ctx, results);
      write_profile(ctx, exact);
    }

    BinghamPoiseuilleScene::Result BinghamPoiseuilleScene::solve(RunContext &ctx, unsigned int m, std::size_t k,
                                                                 const continuum::BinghamPoiseuille &exact)
    {
      const double H     = half_width;
      const double u_max = exact.velocity(0.0);
      const auto   bcs   = continuum::parse_boundary_conditions("0: periodic, 1: periodic, 2: no slip, 3: no slip", 2);
      Result r;
      r.eps   = epsilons[k];
      r.cells = cells_across << m;
      continuum::ViscosityLawMaterial<2>::Parameters p;
      p.bulk_density = 1.0;
      p.gravity[0]   = gradient; // ρ g = G with ρ = 1
      auto material  = std::make_shared<continuum::ViscosityLawMaterial<2>>(laws[k], p);
      continuum::BoxGeometry box;
      box.lower       = {0.0, 0.0};
      box.upper       = {2 * H * cells_along / r.cells, 2 * H};
      box.repetitions = {cells_along, r.cells};
      continuum::StokesParameters st   = settings;
      st.final_regularization_shear_rate = continuation_ratio * r.eps;
      if (st.initial_regularization_shear_rate < st.final_regularization_shear_rate)
        st.initial_regularization_shear_rate = st.final_regularization_shear_rate;
      problem  = std::make_unique<continuum::StokesProblem<2>>(ctx.comm(), box, bcs, material, st);
      r.report = problem->run();
      r.h      = 2 * H / r.cells;
      r.dofs   = problem->n_dofs();
      r.wall   = r.report.wall_time;
      const auto e = problem->velocity_error([&](const dealii::Point<2> &x) {
        return dealii::Tensor<1, 2>({exact.velocity(x[1] - H), 0.0});
      });
      r.l2  = e.l2 / (std::sqrt(box.upper[0] * 2 * H) * u_max);
      r.max = e.max / u_max;
      if (!std::isfinite(r.max))
        throw NumericalFailure("bingham_poiseuille: non-finite velocity error at eps = " + std::to_string(r.eps));
      ctx.log() << "bingham_poiseuille: eps = " << r.eps << " 1/s, " << r.cells << " cells across, "
                << r.dofs << " DoFs: relative errors L2 " << r.l2 << " max " << r.max << "; "
                << r.report.nonlinear_iterations << " nonlinear / " << r.report.linear_iterations
                << " linear iterations, " << r.wall << " s\n";
      return r;
    }

    /// Rates in ε on the finest mesh (last pair), in h at the smallest ε: the
    /// summary's figures of the last run and, for a study, the table and plots.
    void BinghamPoiseuilleScene::write_study(RunContext &ctx, const std::vector<Result> &results) const
    {
      io::Json         &s  = ctx.summary();
      const std::size_t ne = epsilons.size();
      io::Table table({"epsilon_per_s", "cells_across", "h_m", "n_dofs", "error_l2_relative", "error_max_relative",
                       "epsilon_rate_max", "mesh_order_max", "wall_time_s", "nonlinear_iterations",
                       "linear_iterations"});
      // Result i is mesh m = i / ne at epsilon k = i % ne: orders in epsilon
      // along each mesh, in h along each epsilon.
      std::vector<double> eps_rates(results.size(), 0.0), mesh_orders(results.size(), 0.0);
      auto orders_along = [&](std::size_t n, std::size_t stride, std::size_t first, double Result::*resolution,
                              std::vector<double> &into) {
        std::vector<double> x, err;
        for (std::size_t j = 0; j < n; ++j)
          x.push_back(results[first + j * stride].*resolution), err.push_back(results[first + j * stride].max);
        const std::vector<double> p = analysis::observed_orders(x, err);
        for (std::size_t j = 0; j < n; ++j)
          into[first + j * stride] = p[j];
      };
      for (std::size_t m = 0; m < n_meshes; ++m)
        orders_along(ne, 1, m * ne, &Result::eps, eps_rates);
      for (std::size_t k = 0; k < ne; ++k)
        orders_along(n_meshes, ne, k, &Result::h, mesh_orders);
      double eps_rate = 0, mesh_order = 0;
      for (std::size_t i = 0; i < results.size(); ++i)
        {
          const Result &r = results[i];
          const std::size_t k = i % ne, m = i / ne;
          const double er = eps_rates[i], mo = mesh_orders[i];
          if (m + 1 == n_meshes && k + 1 == ne)
            {
              eps_rate   = er;
              mesh_order = mo;
            }
          table.add_row({r.eps, double(r.cells), r.h, double(r.dofs), r.l2, r.max, er, mo, r.wall,
                         double(r.report.nonlinear_iterations), double(r.report.linear_iterations)});
        }
      const Result &last = results.back();
      s["epsilon_per_s"]                = last.eps;
      s["cells_across"]                 = static_cast<unsigned long>(last.cells);
      s["n_dofs"]                       = last.dofs;
      s["velocity_error_l2_relative"]   = last.l2;
      s["velocity_error_max_relative"]  = last.max;
      s["nonlinear_iterations"]         = static_cast<unsigned long>(last.report.nonlinear_iterations);
      s["linear_iterations"]            = static_cast<unsigned long>(last.report.linear_iterations);
      s["solve_wall_time_s"]            = last.wall;
      if (ne > 1)
        s["observed_epsilon_rate_max"] = eps_rate;
      if (n_meshes > 1)
        s["observed_mesh_order_max"] = mesh_order;
      if (!ctx.is_root() || results.size() < 2)
        return;
      table.write_csv(ctx.path("bingham-epsilon-study.csv"));
      io::Plot pe("Bingham Poiseuille: error against epsilon", "epsilon [1/s]", "max relative velocity error [-]");
      io::Plot pw("Bingham Poiseuille: error against wall time", "wall time [s]",
                  "max relative velocity error [-]");
      for (unsigned int m = 0; m < n_meshes; ++m)
        {
          std::vector<double> ev, wv, xv;
          for (std::size_t k = 0; k < ne; ++k)
            {
              ev.push_back(results[m * ne + k].eps);
              wv.push_back(results[m * ne + k].wall);
              xv.push_back(results[m * ne + k].max);
            }
          const std::string label = std::to_string(cells_across << m) + " cells across";
          pe.add({label, ev, xv, "o-"});
          pw.add({label, wv, xv, "o-"});
        }
      pe.log_x().log_y().write_png(ctx.path("bingham-epsilon-study.png"));
      pw.log_x().log_y().write_png(ctx.path("bingham-epsilon-walltime.png"));
    }

    /// The fields of the last run and its profile across the channel against
    /// the plug solution.
    void BinghamPoiseuilleScene::write_profile(RunContext &ctx, const continuum::BinghamPoiseuille &exact) const
    {
      const double H = half_width;
      io::Table profile = problem->line_profile(dealii::Point<2>(0, 0), dealii::Point<2>(0, 2 * H), profile_points);
      std::vector<std::string> names = profile.column_names();
      names.push_back("u_exact_m_per_s");
      io::Table out(names);
      std::vector<double> yv, uv, uev;
      for (std::size_t i = 0; i < profile.n_rows(); ++i)
        {
          std::vector<double> row;
          for (std::size_t c = 0; c < profile.n_columns(); ++c)
            row.push_back(profile.at(i, c));
          const double y = profile.at(i, profile.column_index("y_m"));
          row.push_back(exact.velocity(y - H));
          out.add_row(row);
          yv.push_back(y / H - 1);
          uv.push_back(profile.at(i, profile.column_index("u_x_m_per_s")));
          uev.push_back(row.back());
        }
      if (write_fields && output_format != "hdf5")
        problem->output_results(ctx.output_dir(), "bingham", 0);
      if (write_fields && output_format != "vtu")
        problem->output_hdf5(ctx.output_dir(), "bingham", 0);
      if (!ctx.is_root())
        return;
      out.write_csv(ctx.path("bingham-profile.csv"));
      io::Plot plot("Bingham Poiseuille, Bn = " + std::to_string(exact.bingham_number()).substr(0, 5), "u [m/s]",
                    "(y - H)/H [-]");
      plot.add({"finite elements", uv, yv, "o"}).add({"exact plug solution", uev, yv, "-"});
      plot.write_png(ctx.path("bingham-profile.png"));
    }
  } // namespace

  std::unique_ptr<Scene> make_bingham_poiseuille_scene()
  {
    return std::make_unique<BinghamPoiseuilleScene>();
  }
} // namespace granular
