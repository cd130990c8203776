// The regularised Bingham channel at the extremes (stiff cases): ε from
// 1e-2 down to 1e-8 1/s with both smoothings, and Bingham numbers from
// 1e-2 to 1e3. Walls at y = 0 and 2H, periodic in x, uniform driving
// force G, exact plug solution continuum::BinghamPoiseuille (plug
// |y − H| ≤ y_0 = τ_y/G). Every run continues in δ from a wide value
// down to δ = 0.01 ε, so that δ never masks ε.
#include "test_support.h"

#include <granular/continuum/exact_solutions.h>
#include <granular/rheology/herschel_bulkley.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace granular;
using namespace granular::continuum;

namespace
{
  struct Channel
  {
    double H = 0.5, G = 4.0, tau_y = 0.5, mu_p = 1.0; // [m], [Pa/m], [Pa], [Pa s]
  };

  testing::ScaledRun run_bingham(const Channel &c, rheology::RegularizationType type, double eps,
                                 double initial_delta, unsigned int n_cells, double tolerance)
  {
    const continuum::BinghamPoiseuille exact(c.H, c.G, c.tau_y, c.mu_p);
    rheology::Regularization          reg;
    reg.type    = type;
    reg.epsilon = eps;
    StokesParameters s = testing::tight_settings();
    s.nonlinear_tolerance               = tolerance;
    s.initial_regularization_shear_rate = initial_delta;
    s.final_regularization_shear_rate   = 1e-2 * eps;
    s.max_nonlinear_iterations          = 300;
    return testing::run_force_driven_channel(
      std::make_shared<rheology::HerschelBulkley>(rheology::HerschelBulkleyParameters{c.tau_y, c.mu_p, 1.0}, reg),
      c.H, c.G, n_cells, s, [&](double y) { return exact.velocity(y); }, exact.velocity(0.0));
  }
} // namespace

TEST_CASE("Bingham channel: eps from 1e-2 to 1e-8 converges, error ~ eps down to a floor",
          "[continuum][bingham][stiff]")
{
  testing::ensure_mpi();
  // Defaults of params/bingham-poiseuille.prm: y_0 = H/4 lies on a mesh
  // line at 16 cells across and Q2 holds the sheared parabola exactly, so
  // the discretisation floor lies below every ε error here. Measured (max
  // relative error / ε): Bercovier–Engelman 0.441, 0.376, 0.360, 0.358,
  // 0.358, 0.358, 0.358 for ε = 1e-2 … 1e-8; Papanastasiou 0.452, 0.413,
  // 0.417, 0.417, …; 16–53 Newton iterations, < 0.6 s per run. Both creep
  // in the plug at rates ~ ε (BE: γ̇ = ε r/sqrt(1 − r²), r = τ/τ_y), whose
  // integral over the plug, ε y_0 = 0.44 ε u_max/(1/s), is the error
  // scale; 10 % above it bounds both laws.
  const Channel      c;
  const double       u_max = continuum::BinghamPoiseuille(c.H, c.G, c.tau_y, c.mu_p).velocity(0.0);
  const double       bound = c.tau_y / c.G / u_max; // y_0/u_max [s]: error ≤ bound · ε
  for (const auto type : {rheology::RegularizationType::bercovier_engelman, rheology::RegularizationType::papanastasiou})
    {
      std::vector<double> errors;
      for (double eps = 1e-2; eps > 0.5e-8; eps *= 0.1)
        {
          // ‖R‖ stalls at round-off in the plug's viscosity τ_y/ε: measured
          // 1.2e-9 ‖R_ref‖ at ε = 1e-6 (BE), i.e. ~1.2e-15/ε. Ask for 1e-9
          // or 8 times that floor; the velocity error it leaves is below
          // the ε error (the plug is stiff, so a residual moves it little).
          const double tolerance = std::max(1e-9, 1e-14 / eps);
          const testing::ScaledRun run = run_bingham(c, type, eps, 1.0, 16, tolerance);
          INFO(rheology::to_string(type) << " eps = " << eps << ": max " << run.error.max << ", L2 "
                                         << run.error.l2 << ", Newton " << run.report.nonlinear_iterations
                                         << ", FGMRES " << run.report.linear_iterations);
          CHECK(run.report.stages.back().converged);
          CHECK(run.error.max < 1.1 * bound * eps);
          errors.push_back(run.error.max);
        }
      // One decade per decade; the first pair (1.07 BE, 1.04 P.) carries
      // the O(ε²) part of the smoothing in the sheared zone.
      for (std::size_t k = 1; k < errors.size(); ++k)
        CHECK(std::log10(errors[k - 1] / errors[k]) == Approx(1.0).margin(0.1));
    }
}

TEST_CASE("Bingham channel: Bingham numbers 1e-2 to 1e3 stay accurate", "[continuum][bingham][stiff]")
{
  testing::ensure_mpi();
  // Bn = τ_y H/(μ_p ū) with ū the mean velocity of the Bingham flow itself
  // (the Newtonian ū of BinghamPoiseuille::bingham_number() caps Bn at 3):
  // Bn = 3 s/((1 − s)²(1 + s/2)), s = y_0/H, so Bn → ∞ as the plug fills
  // the channel. G = 4 Pa/m; τ_y = G s H and μ_p = G H² (1 − s)²(1 + s/2)/3
  // so that ū = 1 m/s (G/μ_p grows 1e2-fold over the range); ε = 1e-3 ū/H.
  // With 64 cells across, s = 1 − k/32 puts the plug edges on mesh lines:
  // k = 31, 25, 12, 4, 1 give Bn = 0.098, 0.97, 10.2, 117, 2005 (at 2005
  // the sheared layer is one cell thick; the plug viscosity τ_y/ε is 1e6
  // μ_p). The Bn = 0.01 plug (s = 0.0033) lies inside the centre cells.
  const unsigned int        N = 64;
  const double              H = 0.5, G = 4.0, u_mean = 1.0, eps = 1e-3 * u_mean / H;
  const std::vector<double> s_values = {0.003328, 1 - 31 / 32.0, 1 - 25 / 32.0, 1 - 12 / 32.0, 1 - 4 / 32.0,
                                        1 - 1 / 32.0};
  for (const double s : s_values)
    {
      Channel c;
      c.H     = H;
      c.G     = G;
      c.tau_y = G * s * H;
      c.mu_p  = G * H * H * (1 - s) * (1 - s) * (1 + s / 2) / (3 * u_mean);
      const double Bn = c.tau_y * H / (c.mu_p * u_mean);
      const continuum::BinghamPoiseuille exact(c.H, c.G, c.tau_y, c.mu_p);
      REQUIRE(exact.flow_rate() / (2 * H) == Approx(u_mean).epsilon(1e-12));
      // Round-off floor of ‖R‖/‖R_ref‖ measured 1.1e-8 at Bn = 1: ask 1e-7.
      const testing::ScaledRun run =
        run_bingham(c, rheology::RegularizationType::bercovier_engelman, eps, 10 * u_mean / H, N, 1e-7);
      // The plug creep ε y_0 relative to u_max (see above) is the error
      // scale: measured 0.83, 0.96, 0.96, 0.95, 0.95 of it from Bn = 0.098
      // to 2005. The unaligned Bn = 0.01 plug carries the kink's mesh
      // error instead: 3.5e-6 (creep 2.2e-6).
      const double creep = eps * s * H / exact.velocity(0.0);
      INFO("s = " << s << ", Bn = " << Bn << ": max " << run.error.max << " (creep " << creep << "), L2 "
                  << run.error.l2 << ", Newton " << run.report.nonlinear_iterations << ", FGMRES "
                  << run.report.linear_iterations << ", wall " << run.report.wall_time);
      CHECK(run.report.stages.back().converged);
      if (s > 0.01)
        {
          CHECK(run.error.max < 1.05 * creep);
          CHECK(run.error.max > 0.75 * creep);
        }
      else
        CHECK(run.error.max < 1e-5);
    }
}
