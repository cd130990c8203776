// Steady μ(I) flow down an incline against the Bagnold profile, and the
// one-rank / two-rank equivalence. 2D: x along the slope (periodic), y
// normal to it; no-slip base (id 2), traction-free surface (id 3); gravity
// g (sinθ, −cosθ); 2 × N square coarse cells over the depth h.
#include "test_support.h"

#include <granular/continuum/stokes_problem.h>
#include <granular/continuum/chute_problem.h>
#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/mu_of_i.h>
#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

using namespace granular;
using namespace granular::continuum;

namespace
{
  using testing::chute_depth;
  using testing::chute_geometry;
  using testing::make_chute;
  using testing::run_chute;
  const rheology::MuOfIParameters law; // glass beads, d = 0.5 mm
  constexpr double                depth = chute_depth; // 20 grains
} // namespace

TEST_CASE("Steady mu(I) chute flow converges to the Bagnold profile", "[continuum][chute]")
{
  testing::ensure_mpi();
  const auto study = testing::refinement_study({4, 8, 16, 32}, [](unsigned int n) {
    const testing::ScaledRun run = run_chute(MPI_COMM_WORLD, n);
    return std::make_pair(run.error, run.report);
  });
  // The profile 1 − (1 − z/h)^{3/2} has u'' ~ (h − z)^{-1/2} at the
  // surface: the top cell limits the max error to h^{3/2} and the L2
  // error to h^{3/2} · h^{1/2} = h²; the rest of the layer is smoother.
  // ±0.15 is the pre-asymptotic spread on these meshes.
  testing::check_orders(study, 2.0, 0.15, 1.5, 0.15);
  CHECK(study.max.back() < 1e-3);
}

// Keeping the velocity AMG between Newton iterations changes only the
// preconditioner: the same Bagnold errors to well within the Newton
// tolerance's effect (1e-10 of the residual), in fewer hierarchy builds.
TEST_CASE("Reusing the velocity AMG gives the same chute solution with fewer builds", "[continuum][chute]")
{
  testing::ensure_mpi();
  const testing::ScaledRun fresh  = run_chute(MPI_COMM_WORLD, 16);
  const testing::ScaledRun reused = run_chute(MPI_COMM_WORLD, 16, 0.45, 1e-3, 1e-2, true);
  CHECK(reused.error.max == Approx(fresh.error.max).epsilon(1e-6));
  CHECK(reused.error.l2 == Approx(fresh.error.l2).epsilon(1e-6));
  // Without reuse one hierarchy per linear solve: at least one per Newton
  // iteration and the reference solve.
  CHECK(fresh.report.velocity_amg_builds >= fresh.report.nonlinear_iterations + 1);
  // With reuse one per continuation stage (and the reference solve) plus
  // the rebuilds a stale hierarchy asks for.
  CHECK(reused.report.velocity_amg_builds < fresh.report.velocity_amg_builds / 2);
  // (FGMRES rises, 28 -> 158 here: each fresh solve takes ~2 iterations and
  // the kept hierarchy spans continuation stages a decade of delta apart.
  // Whether reuse pays is a benchmark's question, not this test's.)
}

// Hidden ([.mpi]): on one rank it would compare a run with itself. ctest
// runs it only as continuum:mpi_two_ranks_chute (mpirun -np 2, "[mpi]").
TEST_CASE("Two ranks give the one-rank chute solution", "[continuum][chute][.mpi]")
{
  testing::ensure_mpi();
  // Every rank also solves the problem alone (MPI_COMM_SELF): a 2-rank
  // against a 1-rank solution.
  REQUIRE(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) >= 2);
  const testing::ScaledRun world = run_chute(MPI_COMM_WORLD, 8);
  const testing::ScaledRun self  = run_chute(MPI_COMM_SELF, 8);
  INFO("ranks: " << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD));
  // Nonlinear tolerance 1e-10 and FGMRES 1e-10 of the residual: the two
  // solutions may differ by the solver tolerance, not by discretisation.
  CHECK(world.error.l2 == Approx(self.error.l2).epsilon(1e-6));
  CHECK(world.error.max == Approx(self.error.max).epsilon(1e-6));
  const auto u_w = world.profile.column("u_x_m_per_s"), u_s = self.profile.column("u_x_m_per_s");
  const auto p_w = world.profile.column("p_Pa"), p_s = self.profile.column("p_Pa");
  for (std::size_t i = 0; i < u_w.size(); ++i)
    {
      CHECK(u_w[i] == Approx(u_s[i]).epsilon(1e-8).margin(1e-10));
      CHECK(p_w[i] == Approx(p_s[i]).epsilon(1e-8).margin(1e-8));
    }
}

TEST_CASE("The chute pressure is lithostatic and the profile CSV has the fields", "[continuum][chute][output]")
{
  testing::ensure_mpi();
  const double                   angle = 0.45;
  const continuum::BagnoldProfile exact(law, chute_geometry(angle));
  const auto                     problem = make_chute(MPI_COMM_WORLD, 8, angle);
  problem->run();
  // P = φρ_p g cosθ (h − z) is linear: Q1 holds it exactly, so the FE
  // pressure equals it to solver tolerance (nonlinear tolerance 1e-10).
  const io::Table profile = problem->line_profile(dealii::Point<2>(0, 0), dealii::Point<2>(0, depth), 9);
  const auto      y = profile.column("y_m"), p = profile.column("p_Pa"), I = profile.column("inertial_number");
  for (std::size_t i = 0; i < y.size(); ++i)
    CHECK(p[i] == Approx(exact.pressure(y[i])).epsilon(1e-7).margin(1e-7 * exact.pressure(0)));
  // Uniform I(θ) away from the surface (I there is 0/0-limited by δ, ε).
  for (std::size_t i = 0; i + 2 < y.size(); ++i)
    CHECK(I[i] == Approx(exact.inertial_number()).epsilon(2e-2));
  CHECK(profile.column_index("viscosity_Pa_s") < profile.n_columns());
  CHECK(profile.column_index("shear_rate_per_s") < profile.n_columns());

  // One directory per run (under mpirun all ranks share it): rank 0
  // clears it, the others wait, so no rank races another's file removal.
  const auto dir  = std::filesystem::temp_directory_path() / "granular-test-continuum-output";
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (root)
    std::filesystem::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  problem->output_results(dir, "chute", 0);
  problem->output_results(dir, "chute", 1);
  if (!root)
    return;
  CHECK(std::filesystem::exists(dir / "chute_0001.pvtu"));
  CHECK(std::filesystem::exists(dir / "chute.pvd"));
  profile.write_csv(dir / "profile.csv");
  CHECK(io::Table::read_csv(dir / "profile.csv").n_rows() == 9);
}

TEST_CASE("Below the static friction angle the chute creeps only at the regularisation rate",
          "[continuum][chute][static]")
{
  testing::ensure_mpi();
  // tanθ = 0.309 < μ_s = 0.38: the exact state is u = 0. The smoothed yield
  // term μ_s P/sqrt(γ̇² + ε_eff²) (law ε and continuation δ combine to
  // ε_eff² = ε² + δ²) carries τ = tanθ P only by creeping at the uniform
  // rate γ̇ = ε_eff r/sqrt(1 − r²), r = tanθ/μ_s, so u(h) = γ̇ h; the
  // rate-dependent part of μ(I) adds ~I/I_0 ~ 1e-5 to that.
  const double angle = 0.3, eps_eff = std::sqrt(1e-3 * 1e-3 + 1e-2 * 1e-2);
  const double r     = std::tan(angle) / law.mu_s;
  const auto problem = make_chute(MPI_COMM_WORLD, 8, angle);
  const auto report  = problem->run();
  CHECK(report.stages.back().converged);
  const ErrorNorms u = problem->velocity_error([](const dealii::Point<2> &) { return dealii::Tensor<1, 2>(); });
  CHECK(u.max == Approx(eps_eff * r / std::sqrt(1 - r * r) * depth).epsilon(1e-2));
}

TEST_CASE("Above the mu_2 angle no steady chute flow exists: numerical failure", "[continuum][chute][static]")
{
  testing::ensure_mpi();
  // tanθ = 0.7 > μ_2 = 0.64: the friction cannot balance gravity at any I,
  // the layer accelerates without bound, and the solver must say so
  // rather than return a profile.
  bool thrown = false;
  try
    {
      make_chute(MPI_COMM_WORLD, 4, std::atan(0.7))->run();
    }
  catch (const NumericalFailure &e)
    {
      thrown = true;
      CHECK_THAT(std::string(e.what()), Catch::Contains("did not converge") && Catch::Contains("linear iterations"));
    }
  CHECK(thrown);
}

TEST_CASE("Chute flow near both ends of the flowing range matches Bagnold", "[continuum][chute][stiff]")
{
  testing::ensure_mpi();
  // tanθ = 0.39 (just above μ_s = 0.38: I = 0.011, a near-plug with
  // η ~ μ_s P/γ̇ very large at the base) and tanθ = 0.625 (just below
  // μ_2 = 0.64: I = 4.5, fast and nearly rate-independent friction). At
  // N = 16 the default angle gives a max error of 2.3e-4 u(h); the stiff
  // ends must stay within about four times that.
  for (const double tan_theta : {0.39, 0.625})
    {
      const testing::ScaledRun run = run_chute(MPI_COMM_WORLD, 16, std::atan(tan_theta));
      INFO("tan(theta) = " << tan_theta << ": L2 " << run.error.l2 << ", max " << run.error.max
                           << ", Newton " << run.report.nonlinear_iterations);
      CHECK(run.report.stages.back().converged);
      CHECK(run.error.max < 1e-3);
    }
}
