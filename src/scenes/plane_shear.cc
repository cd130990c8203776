// Scene `plane_shear`: simple shear of a μ(I) layer of thickness h between
// plates (bottom fixed, top moving at V, periodic in x, gravity off) at an
// imposed normal stress P, solved with the continuum Stokes solver.
//
// Exact state (rheology/exact_solutions.h, plane_shear): u = V y/h,
// γ̇ = V/h, uniform I = γ̇ d/sqrt(P/ρ_p), τ = μ(I) P, φ = φ(I).
//
// Imposing P: with no traction-free face the FE pressure p_h is defined up
// to a constant and the solver removes its mean. The material below hands
// the law P + p_h, i.e. the reference (mean) pressure is fixed at P and the
// FE solves only for the deviation (zero in the exact state). A
// traction-free top would instead give P = 0 at the plate.
#include "continuum_solver_parameters.h"

#include <granular/analysis/series_statistics.h>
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

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    /// ViscosityLawMaterial seen at the pressure P_ref + p_h.
    class ShiftedPressureMaterial : public continuum::MaterialModel<2>
    {
    public:
      ShiftedPressureMaterial(std::shared_ptr<const continuum::MaterialModel<2>> base, double reference_pressure)
        : base(std::move(base)), p_ref(reference_pressure)
      {}
      void evaluate(const continuum::MaterialInputs<2> &in, continuum::MaterialOutputs<2> &out) const override
      {
        continuum::MaterialInputs<2> shifted = in;
        for (double &p : shifted.pressure)
          p += p_ref;
        base->evaluate(shifted, out);
      }

    private:
      std::shared_ptr<const continuum::MaterialModel<2>> base;
      double                                             p_ref;
    };

    class PlaneShearScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      continuum::StokesParameters               settings;
      std::shared_ptr<rheology::ViscosityLaw> law;
      std::optional<rheology::MuOfIParameters> mu_of_i;
      std::optional<rheology::LinearDilatancy> dilatancy;
      double       gap = 0.01, wall_velocity = 0.4, normal_stress = 100, minimum_pressure = 1e-6;
      unsigned int cells_across = 8, cells_along = 2, profile_points = 21;
      bool         write_fields = true;
    };

    void PlaneShearScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection("Plane shear");
      prm.declare_entry("Gap", "0.01", Patterns::Double(1e-6, 1e3), "[m] Distance h between the plates.");
      prm.declare_entry("Wall velocity", "0.4", Patterns::Double(0, 1e3),
                        "[m/s] Velocity V of the top plate along x (the bottom plate is fixed); must be > 0.");
      prm.declare_entry("Normal stress", "100", Patterns::Double(0, 1e9),
                        "[Pa] Imposed normal stress P: the reference (mean) pressure the law sees; must be > 0.");
      prm.declare_entry("Cells across gap", "8", Patterns::Integer(1, 4096), "[-] Cells over h.");
      prm.declare_entry("Cells along x", "2", Patterns::Integer(1, 1024),
                        "[-] Cells along the periodic direction (square cells).");
      prm.declare_entry("Minimum pressure", "1e-6", Patterns::Double(1e-300, 1e9),
                        "[Pa] Floor applied to P + p_h before the law sees it.");
      prm.declare_entry("Profile points", "21", Patterns::Integer(2, 100000),
                        "[-] Points of the profile across the gap written to plane-shear-profile.csv.");
      prm.declare_entry("Write fields", "true", Patterns::Bool(),
                        "[-] Write plane-shear.pvd/.pvtu for ParaView.");
      prm.leave_subsection();
      scenes::declare_continuum_solver_parameters(prm, scenes::Stepping::steady);
    }

    void PlaneShearScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Plane shear");
      gap              = prm.get_double("Gap");
      wall_velocity    = prm.get_double("Wall velocity");
      normal_stress    = prm.get_double("Normal stress");
      cells_across     = prm.get_integer("Cells across gap");
      cells_along      = prm.get_integer("Cells along x");
      minimum_pressure = prm.get_double("Minimum pressure");
      profile_points   = prm.get_integer("Profile points");
      write_fields     = prm.get_bool("Write fields");
      prm.leave_subsection();
      if (!(wall_velocity > 0))
        throw InputError("Plane shear/Wall velocity must be > 0 [m/s] (uniform shear needs I > 0), got " +
                         std::to_string(wall_velocity));
      if (!(normal_stress > 0))
        throw InputError("Plane shear/Normal stress must be > 0 [Pa], got " + std::to_string(normal_stress));
      settings.parse_parameters(prm);
      const rheology::RheologyParameters rh = rheology::parse_rheology_parameters(prm);
      if (rh.law_name != "mu(I)")
        throw InputError("plane_shear: Rheology/Law must be mu(I) (the exact state is the mu(I) one), got " +
                         rh.law_name);
      law       = rh.create_law();
      mu_of_i   = rh.mu_of_i;
      dilatancy = rheology::create_dilatancy_law(prm);
      if (!(normal_stress > mu_of_i->pressure_floor))
        throw InputError("Plane shear/Normal stress must exceed Rheology/mu(I)/Pressure floor");
    }

    void PlaneShearScene::run(RunContext &ctx)
    {
      const double rate  = wall_velocity / gap;
      const auto   exact = continuum::plane_shear(*mu_of_i, *dilatancy, normal_stress, rate);

      continuum::ViscosityLawMaterial<2>::Parameters p;
      p.bulk_density     = dilatancy->solid_fraction(exact.inertial_number) * mu_of_i->grain_density;
      p.minimum_pressure = minimum_pressure;
      p.grain_diameter   = mu_of_i->grain_diameter;
      p.particle_density = mu_of_i->grain_density; // gravity stays zero
      auto material      = std::make_shared<ShiftedPressureMaterial>(
        std::make_shared<continuum::ViscosityLawMaterial<2>>(law, p), normal_stress);

      continuum::BoxGeometry box;
      box.lower       = {0.0, 0.0};
      box.upper       = {gap * cells_along / cells_across, gap};
      box.repetitions = {cells_along, cells_across};
      std::ostringstream bc;
      bc.precision(17);
      bc << "0: periodic, 1: periodic, 2: no slip, 3: velocity " << wall_velocity << " 0";
      const auto bcs = continuum::parse_boundary_conditions(bc.str(), 2);
      continuum::StokesProblem<2> problem(ctx.comm(), box, bcs, material, settings);
      const continuum::SolveReport report = problem.run();

      const auto e = problem.velocity_error([&](const dealii::Point<2> &x) {
        return dealii::Tensor<1, 2>({wall_velocity * x[1] / gap, 0.0});
      });
      const double area = box.upper[0] * gap;

      // Stress and friction from the FE fields across the gap.
      io::Table profile = problem.line_profile(dealii::Point<2>(0.5 * box.upper[0], 0),
                                               dealii::Point<2>(0.5 * box.upper[0], gap), profile_points);
      const std::size_t cy = profile.column_index("y_m"), cu = profile.column_index("u_x_m_per_s"),
                        cp = profile.column_index("p_Pa"), ce = profile.column_index("viscosity_Pa_s"),
                        cg = profile.column_index("shear_rate_per_s"), ci = profile.column_index("inertial_number");
      std::vector<std::string> names = profile.column_names();
      names.insert(names.end(), {"u_exact_m_per_s", "shear_stress_Pa", "friction_fe", "friction_exact",
                                 "solid_fraction_fe"});
      io::Table out(names);
      std::vector<double> yv, uv, muv, muev, Iv, rate_v, pv;
      for (std::size_t i = 0; i < profile.n_rows(); ++i)
        {
          const double y = profile.at(i, cy), P = normal_stress + profile.at(i, cp);
          const double tau = profile.at(i, ce) * profile.at(i, cg);
          const double mu  = tau / P;
          const double I   = profile.at(i, ci);
          std::vector<double> row;
          for (std::size_t c = 0; c < profile.n_columns(); ++c)
            row.push_back(profile.at(i, c));
          row.insert(row.end(), {wall_velocity * y / gap, tau, mu, exact.friction, dilatancy->solid_fraction(I)});
          out.add_row(row);
          yv.push_back(y / gap);
          uv.push_back(profile.at(i, cu) / wall_velocity);
          muv.push_back(mu);
          muev.push_back(exact.friction);
          Iv.push_back(I);
          rate_v.push_back(profile.at(i, cg));
          pv.push_back(profile.at(i, cp));
        }
      const double err_mu   = analysis::max_relative_deviation(muv, exact.friction, exact.friction);
      const double err_I    = analysis::max_relative_deviation(Iv, exact.inertial_number, exact.inertial_number);
      const double err_rate = analysis::max_relative_deviation(rate_v, rate, rate);
      const double dev_p    = analysis::max_relative_deviation(pv, 0.0, normal_stress);
      const double mu_mean = analysis::mean(muv), I_mean = analysis::mean(Iv);
      if (!std::isfinite(err_mu) || !std::isfinite(e.max))
        throw NumericalFailure("plane_shear: non-finite friction or velocity error");

      io::Json &s = ctx.summary();
      s["pressure_model"]                = "P + p_h: reference (mean) pressure fixed at Normal stress, "
                                           "FE solves the deviation (mean removed)";
      s["shear_rate_per_s"]              = rate;
      s["inertial_number_exact"]         = exact.inertial_number;
      s["friction_exact"]                = exact.friction;
      s["shear_stress_exact_Pa"]         = exact.shear_stress;
      s["solid_fraction_exact"]          = exact.solid_fraction;
      s["inertial_number_fe"]            = I_mean;
      s["friction_fe"]                   = mu_mean;
      s["solid_fraction_fe"]             = dilatancy->solid_fraction(I_mean);
      s["friction_error_max_relative"]   = err_mu;
      s["inertial_number_error_max_relative"] = err_I;
      s["shear_rate_error_max_relative"] = err_rate;
      s["pressure_deviation_max_relative"] = dev_p;
      s["velocity_error_l2_relative"]    = e.l2 / (std::sqrt(area) * wall_velocity);
      s["velocity_error_max_relative"]   = e.max / wall_velocity;
      s["n_dofs"]                        = report.n_dofs;
      s["nonlinear_iterations"]          = static_cast<unsigned long>(report.nonlinear_iterations);
      s["linear_iterations"]             = static_cast<unsigned long>(report.linear_iterations);
      s["solve_wall_time_s"]             = report.wall_time;
      ctx.log() << "plane_shear: I = " << exact.inertial_number << ", mu(I) = " << exact.friction
                << ", phi(I) = " << exact.solid_fraction << "; FE mu " << mu_mean << " (max rel. error "
                << err_mu << "), velocity max rel. error " << e.max / wall_velocity << "; "
                << report.nonlinear_iterations << " nonlinear / " << report.linear_iterations
                << " linear iterations, " << report.wall_time << " s\n";

      if (write_fields)
        problem.output_results(ctx.output_dir(), "plane-shear", 0);
      if (!ctx.is_root())
        return;
      out.write_csv(ctx.path("plane-shear-profile.csv"));
      io::Plot plot("Plane shear, I = " + std::to_string(exact.inertial_number).substr(0, 6) +
                      ", mu(I) = " + std::to_string(exact.friction).substr(0, 6),
                    "u/V [-]  and  mu = tau/P [-]", "y/h [-]");
      plot.add({"u/V, finite elements", uv, yv, "o"});
      plot.add({"u/V exact", yv, yv, "-"});
      plot.add({"tau/P, finite elements", muv, yv, "s"});
      plot.add({"mu(I) exact", muev, yv, "--"});
      plot.write_png(ctx.path("plane-shear-profile.png"));
    }
  } // namespace

  std::unique_ptr<Scene> make_plane_shear_scene()
  {
    return std::make_unique<PlaneShearScene>();
  }
} // namespace granular
