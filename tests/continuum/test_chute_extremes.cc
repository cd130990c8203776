// The μ(I) chute at the edges of the flowing range (stiff, extreme cases),
// closer to them than test_chute.cc goes: tanθ one
// thousandth above μ_s (I = 1.1e-3, a near-plug whose viscosity μ P/γ̇ is
// ~1e3 times the default run's) and one thousandth below μ_s (static).
// Above μ_2 (no steady state) is test_chute.cc's tanθ = 0.7 case; a case
// closer to μ_2 was dropped because a failing solve runs all its Newton
// iterations (34 s on 2 ranks). Glass beads, h = 10 mm (test_support).
#include "test_support.h"

#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/mu_of_i.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::continuum;

TEST_CASE("Chute at tan(theta) = mu_s + 1e-3 (I -> 0) converges to Bagnold", "[continuum][chute][stiff]")
{
  testing::ensure_mpi();
  // I(θ) = I_0 (tanθ − μ_s)/(μ_2 − tanθ) = 1.08e-3, base shear rate
  // 0.5 1/s, u(h) = 3.4 mm/s. Every smoothing lowers the yield part by
  // μ_s (ε_eff/γ̇)²/2, which moves tanθ − μ_s = 1e-3 and hence I by the
  // relative amount 190 (ε_eff/γ̇)²: the default ε = 1e-3, δ = 1e-2 1/s
  // would shift I by 8 %. ε = 1e-5 and δ → 1e-4 1/s make that 8e-6.
  const double                   angle = std::atan(0.381);
  const continuum::BagnoldProfile exact(rheology::MuOfIParameters{}, testing::chute_geometry(angle));
  REQUIRE(exact.inertial_number() == Approx(0.279e-3 / 0.259).epsilon(1e-12));
  const testing::ScaledRun run = testing::run_chute(MPI_COMM_WORLD, 16, angle, 1e-5, 1e-4);
  INFO("near mu_s: max " << run.error.max << ", L2 " << run.error.l2 << ", Newton "
                          << run.report.nonlinear_iterations << ", FGMRES " << run.report.linear_iterations);
  CHECK(run.report.stages.back().converged);
  // Measured: max 2.2e-4, L2 2.6e-5 of u(h) (24 Newton, 37 FGMRES over 8
  // stages), the same as the default angle's 2.3e-4 at N = 16: the
  // near-plug does not cost accuracy. Bound 1e-3 as in test_chute.cc.
  CHECK(run.error.max < 1e-3);
}

TEST_CASE("Chute at tan(theta) = mu_s - 1e-3 returns the static state", "[continuum][chute][static][stiff]")
{
  testing::ensure_mpi();
  // No flow exists: friction μ_s P exceeds the driving stress tanθ P by
  // only 0.26 %. The smoothed yield term carries tanθ P by creeping at
  // γ̇ = ε_eff r/sqrt(1 − r²) (r = tanθ/μ_s = 0.99737, so 13.8 ε_eff; see
  // test_chute.cc), and the rate-dependent part of μ(I) can only slow it.
  // With ε = 1e-5 and δ → 1e-4 1/s, ε_eff = 1.005e-4 1/s: u(h) ≤ 1.4e-5
  // m/s, 4e-3 of u(h) = 3.4 mm/s one thousandth above μ_s.
  const double angle   = std::atan(0.379);
  const double eps_eff = std::sqrt(1e-5 * 1e-5 + 1e-4 * 1e-4);
  const double r       = 0.379 / rheology::MuOfIParameters{}.mu_s;
  const double creep   = eps_eff * r / std::sqrt(1 - r * r) * testing::chute_depth;
  const auto   problem = testing::make_chute(MPI_COMM_WORLD, 16, angle, 1e-5, 1e-4);
  const SolveReport report = problem->run();
  const ErrorNorms  u = problem->velocity_error([](const dealii::Point<2> &) { return dealii::Tensor<1, 2>(); });
  INFO("below mu_s: u max " << u.max << " (creep bound " << creep << "), Newton " << report.nonlinear_iterations
                            << ", FGMRES " << report.linear_iterations);
  CHECK(report.stages.back().converged);
  CHECK(std::isfinite(u.max));
  // Measured u max = 1.3790e-5 m/s = 0.9974 of the creep rate formula (the
  // rate-dependent friction slows it slightly): the static state, to the
  // regularisation, and not a NaN or an unconverged profile.
  CHECK(u.max <= 1.01 * creep);
  CHECK(u.max >= 0.95 * creep);
}
