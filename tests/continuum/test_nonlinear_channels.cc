// Nonlinear channel flows with closed-form solutions: a shear-thinning
// power law (n = 1/2) and a regularised Bingham fluid. Both driven by a
// uniform force G per volume between no-slip walls at y = 0 and y = 2H,
// periodic along x, on square cells (2 × N coarse cells, no refinement).
#include "test_support.h"

#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/viscosity_law_material.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/herschel_bulkley.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::continuum;

namespace
{
  constexpr double G = 4.0, H = 0.5; // [N/m^3], half width [m]

  using ChannelRun = testing::ScaledRun;

  ChannelRun run_channel(const rheology::HerschelBulkleyParameters &law, double epsilon,
                         unsigned int n_cells, const StokesParameters &settings,
                         const std::function<double(double)> &exact, double u_max)
  {
    rheology::Regularization reg;
    reg.type    = rheology::RegularizationType::bercovier_engelman;
    reg.epsilon = epsilon;
    return testing::run_force_driven_channel(std::make_shared<rheology::HerschelBulkley>(law, reg), H, G,
                                             n_cells, settings, exact, u_max);
  }

  // τ = K |γ̇|^{n−1} γ̇ with τ(y) = G y about the centre gives
  // u = n/(n+1) (G/K)^{1/n} [H^{(n+1)/n} − |y|^{(n+1)/n}].
  double power_law_velocity(double n, double K, double y)
  {
    const double e = (n + 1) / n;
    return n / (n + 1) * std::pow(G / K, 1 / n) * (std::pow(H, e) - std::pow(std::abs(y), e));
  }

  StokesParameters continuation_settings(NonlinearSolver solver)
  {
    StokesParameters s                    = testing::tight_settings(solver);
    s.initial_regularization_shear_rate = 1.0;  // the wall shear rate is G²H²/K² = 4 1/s
    s.final_regularization_shear_rate   = 1e-5;
    s.max_nonlinear_iterations          = 200;
    return s;
  }
} // namespace

TEST_CASE("Power-law Poiseuille flow converges at third order", "[continuum][power-law]")
{
  testing::ensure_mpi();
  const rheology::HerschelBulkleyParameters law{0.0, 1.0, 0.5};
  const auto exact = [](double y) { return power_law_velocity(0.5, 1.0, y); };
  const double u_max = exact(0.0);
  // u = U(1 − |y/H|³) is smooth on every cell (the centre is a mesh node),
  // so Q2 should give h³ in L2 and at the sampled points; regularisation
  // (δ = 1e-5, ε = 1e-6 1/s) moves u by < 1e-9 u_max, far below these errors.
  const auto study = testing::refinement_study({4, 8, 16, 32}, [&](unsigned int n) {
    const ChannelRun run =
      run_channel(law, 1e-6, n, continuation_settings(NonlinearSolver::newton), exact, u_max);
    return std::make_pair(run.error, run.report);
  });
  // 3 expected; the margins cover the pre-asymptotic coarse pairs.
  testing::check_orders(study, 3.0, 0.35, 3.0, 0.5);
  CHECK(study.l2.back() < 1e-4);
}

TEST_CASE("Newton and Picard reach the same power-law solution", "[continuum][power-law][newton]")
{
  testing::ensure_mpi();
  const rheology::HerschelBulkleyParameters law{0.0, 1.0, 0.5};
  const auto   exact = [](double y) { return power_law_velocity(0.5, 1.0, y); };
  const double u_max = exact(0.0);
  const ChannelRun newton = run_channel(law, 1e-6, 8, continuation_settings(NonlinearSolver::newton), exact, u_max);
  const ChannelRun picard = run_channel(law, 1e-6, 8, continuation_settings(NonlinearSolver::picard), exact, u_max);
  INFO("Newton " << newton.report.nonlinear_iterations << " / Picard " << picard.report.nonlinear_iterations
                 << " nonlinear iterations");
  // Same discrete solution: the errors agree to far below their size.
  CHECK(newton.error.l2 == Approx(picard.error.l2).epsilon(1e-5));
  // Picard contracts by about |1 − n| = 1/2 per step, Newton quadratically.
  CHECK(newton.report.nonlinear_iterations < picard.report.nonlinear_iterations);
  CHECK(newton.report.stages.back().nonlinear_iterations <= 6);
}

TEST_CASE("Regularised Bingham Poiseuille flow approaches the plug solution as eps -> 0",
          "[continuum][bingham]")
{
  testing::ensure_mpi();
  const double tau_y = 0.5, mu_p = 1.0; // plug half width τ_y/G = H/4: a mesh node at N = 32
  const continuum::BinghamPoiseuille exact_flow(H, G, tau_y, mu_p);
  REQUIRE(exact_flow.flowing());
  const auto   exact = [&](double y) { return exact_flow.velocity(y); };
  const double u_max = exact(0.0);
  std::vector<double> errors;
  for (double eps : {1e-1, 1e-2, 1e-3})
    {
      StokesParameters s = testing::tight_settings();
      // As ε → 0 the Jacobian's condition number grows like 1/ε and the
      // residual stalls near 1e-11 of its start; 1e-9 is still 1e-7 of
      // the smallest error measured here.
      s.nonlinear_tolerance               = 1e-9;
      s.initial_regularization_shear_rate = 1.0;
      s.final_regularization_shear_rate   = 1e-2 * eps;
      s.max_nonlinear_iterations          = 200;
      const ChannelRun run = run_channel({tau_y, mu_p, 1.0}, eps, 32, s, exact, u_max);
      INFO("eps = " << eps << ": L2 " << run.error.l2 << ", max " << run.error.max << ", Newton "
                    << run.report.nonlinear_iterations);
      CHECK(run.report.stages.back().converged);
      errors.push_back(run.error.max);
    }
  // The regularisation error falls like ε (the smoothed plug creeps at
  // rates ~ ε), i.e. one decade per decade; ±0.25 leaves room for the h²
  // kink error of the plug edge (~1e-5 at N = 32) at the smallest ε.
  CHECK(std::log10(errors[0] / errors[1]) == Approx(1.0).margin(0.25));
  CHECK(std::log10(errors[1] / errors[2]) == Approx(1.0).margin(0.25));
  CHECK(errors[2] < 1e-2);
}
