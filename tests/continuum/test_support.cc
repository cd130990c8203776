#include "test_support.h"

#include <granular/continuum/chute_problem.h>
#include <granular/continuum/viscosity_law_material.h>

#include <deal.II/base/mpi.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

namespace granular::continuum::testing
{
  void ensure_mpi()
  {
    // deal.II's MPI_InitFinalize sets up MPI, p4est and the thread limit.
    // It is created on the heap and never destroyed: as a static its
    // destructor would run after deal.II's vector pools (created later, so
    // destroyed earlier) and crash at exit. MPI_Finalize is registered with
    // atexit instead, after construction, so it runs before the statics
    // that existed before it and after every pool created during the tests.
    static const bool initialised = [] {
      static int    argc   = 1;
      static char   name[] = "test_continuum";
      static char  *args[] = {name, nullptr};
      static char **argv   = args;
      new dealii::Utilities::MPI::MPI_InitFinalize(argc, argv, 1);
      std::atexit([] {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised)
          MPI_Finalize();
      });
      return true;
    }();
    (void)initialised;
  }

  BoxGeometry box_2d(double width, double height, unsigned int nx, unsigned int ny)
  {
    BoxGeometry g;
    g.lower       = {0.0, 0.0};
    g.upper       = {width, height};
    g.repetitions = {nx, ny};
    return g;
  }

  StokesParameters tight_settings(NonlinearSolver solver)
  {
    StokesParameters s;
    s.nonlinear_solver         = solver;
    s.nonlinear_tolerance      = 1e-11;
    s.linear_tolerance         = 1e-10;
    s.max_nonlinear_iterations = 100;
    return s;
  }

  RefinementStudy refinement_study(const std::vector<unsigned int> &cells,
                                   const std::function<std::pair<ErrorNorms, SolveReport>(unsigned int)> &solve)
  {
    RefinementStudy study;
    for (const unsigned int n : cells)
      {
        const auto [error, report] = solve(n);
        study.l2.push_back(error.l2);
        study.max.push_back(error.max);
        INFO("N = " << n << ": L2 " << error.l2 << ", max " << error.max << ", Newton "
                    << report.nonlinear_iterations << ", FGMRES " << report.linear_iterations);
        CHECK(report.stages.back().converged);
      }
    return study;
  }

  void check_orders(const RefinementStudy &study, double l2_order, double l2_margin,
                    double max_order, double max_margin)
  {
    for (std::size_t k = 1; k < study.l2.size(); ++k)
      {
        const double o_l2 = std::log2(study.l2[k - 1] / study.l2[k]);
        const double o_mx = std::log2(study.max[k - 1] / study.max[k]);
        INFO("refinement " << k << ": L2 order " << o_l2 << ", max order " << o_mx);
        CHECK(o_l2 == Approx(l2_order).margin(l2_margin));
        CHECK(o_mx == Approx(max_order).margin(max_margin));
      }
  }

  ScaledRun run_force_driven_channel(std::shared_ptr<const rheology::ViscosityLaw> law,
                                     double half_width, double force, unsigned int n_cells,
                                     const StokesParameters &settings, const std::function<double(double)> &exact,
                                     double u_max)
  {
    const double H = half_width;
    ViscosityLawMaterial<2>::Parameters p;
    p.bulk_density = 1.0;
    p.gravity[0]   = force;
    auto material  = std::make_shared<ViscosityLawMaterial<2>>(std::move(law), p);
    const double width = 2 * (2 * H) / n_cells;
    const auto   bcs   = parse_boundary_conditions("0: periodic, 1: periodic, 2: no slip, 3: no slip", 2);
    StokesProblem<2> problem(MPI_COMM_WORLD, box_2d(width, 2 * H, 2, n_cells), bcs, material, settings);
    ScaledRun run;
    run.report = problem.run();
    run.error  = problem.velocity_error(
      [&](const dealii::Point<2> &x) { return dealii::Tensor<1, 2>({exact(x[1] - H), 0.0}); });
    run.error.l2 /= std::sqrt(width * 2 * H) * u_max;
    run.error.max /= u_max;
    return run;
  }

  continuum::ChuteGeometry chute_geometry(double angle)
  {
    continuum::ChuteGeometry geo;
    geo.depth = chute_depth;
    geo.angle = angle;
    return geo;
  }

  std::unique_ptr<StokesProblem<2>> make_chute(MPI_Comm comm, unsigned int n_cells, double angle, double epsilon,
                                               double final_delta, bool reuse_amg)
  {
    const rheology::MuOfIParameters law;
    const continuum::ChuteGeometry geo = chute_geometry(angle);
    rheology::Regularization      reg;
    reg.type    = rheology::RegularizationType::bercovier_engelman;
    reg.epsilon = epsilon; // 1e-3 1/s: γ̇ < ε only within 1e-10 h of the surface at I = 0.18

    ChuteSetup setup;
    setup.depth              = chute_depth;
    setup.angle              = angle;
    setup.bulk_density       = geo.solid_fraction * law.grain_density;
    setup.gravity            = geo.gravity;
    setup.cells_across_depth = n_cells;
    setup.cells_along_slope  = 2;
    setup.grain_diameter     = law.grain_diameter;
    setup.particle_density   = law.grain_density;

    StokesParameters s                    = tight_settings();
    s.nonlinear_tolerance               = 1e-10;
    s.initial_regularization_shear_rate = 100; // of the order of the base shear rate, 84 1/s
    s.final_regularization_shear_rate   = final_delta;
    s.max_nonlinear_iterations          = 40;
    s.reuse_velocity_amg                = reuse_amg;
    return make_chute_problem(comm, setup, std::make_shared<rheology::MuOfI>(law, reg), s);
  }

  ScaledRun run_chute(MPI_Comm comm, unsigned int n_cells, double angle, double epsilon, double final_delta,
                      bool reuse_amg)
  {
    const rheology::MuOfIParameters law;
    const continuum::BagnoldProfile  exact(law, chute_geometry(angle));
    const auto problem = make_chute(comm, n_cells, angle, epsilon, final_delta, reuse_amg);
    const double                    width   = 2 * chute_depth / n_cells;
    ScaledRun                       run;
    run.report = problem->run();
    run.error  = problem->velocity_error(
      [&](const dealii::Point<2> &x) { return dealii::Tensor<1, 2>({exact.velocity(x[1]), 0.0}); });
    const double u_s = exact.surface_velocity();
    run.error.l2 /= std::sqrt(width * chute_depth) * u_s;
    run.error.max /= u_s;
    run.profile = problem->line_profile(dealii::Point<2>(width / 3, 0), dealii::Point<2>(width / 3, chute_depth), 11);
    return run;
  }
} // namespace granular::continuum::testing
