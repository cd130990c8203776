// The 1D method-of-lines start-up model (ARKStep DIRK) against
//  (a) the exact Newtonian series (Stokes' first problem in a finite layer),
//  (b) the exact initial acceleration of a μ(I) layer started from a
//      uniformly sheared state, and
//  (c) the steady Bagnold profile at late time,
// with the observed convergence orders under grid refinement.

#include <granular/core/errors.h>
#include <granular/continuum/chute_startup_reference.h>
#include <granular/rheology/mu_of_i.h>
#include <granular/rheology/newtonian.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <vector>

using namespace granular;
using namespace granular::rheology;
using namespace granular::continuum;

namespace
{
  double max_error(const ChuteStartup1D &model, const std::function<double(double)> &exact)
  {
    const auto u = model.velocity();
    double     e = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i)
      e = std::max(e, std::abs(u[i] - exact(model.nodes()[i])));
    return e;
  }

  MuOfI glass_beads()
  {
    // ε = 1e-3 1/s against γ̇ ≳ 1 1/s in the flowing layer: the relative
    // stress change ε²/2γ̇² is below 1e-6 except within ~1e-8 m of the surface.
    Regularization reg;
    reg.type    = RegularizationType::bercovier_engelman;
    reg.epsilon = 1e-3;
    return MuOfI(MuOfIParameters{}, reg);
  }

  ChuteStartupOptions chute_24_degrees(unsigned int n_cells)
  {
    ChuteStartupOptions set;
    set.geometry.angle     = 24.0 * M_PI / 180; // I(θ) = 0.093, u(h) = 0.289 m/s for h = 1 cm
    set.n_cells            = n_cells;
    set.relative_tolerance = 1e-9;
    set.absolute_tolerance = 1e-12;
    return set;
  }
} // namespace

TEST_CASE("Newtonian start-up converges to the exact series at second order", "[continuum][startup]")
{
  ChuteStartupOptions set;
  set.relative_tolerance = 1e-10; // time error ≪ the 1e-6 spatial error of the finest grid
  set.absolute_tolerance = 1e-13;
  const double    eta = 1.95, rho = set.grain_density;
  const Newtonian law(eta);
  const double    nu = eta / (set.geometry.solid_fraction * rho), h = set.geometry.depth;
  const double    u_steady = set.geometry.gravity * std::sin(set.geometry.angle) * h * h / (2 * nu);
  for (double fraction : {0.01, 0.1})
    {
      const double        t = fraction * h * h / nu;
      std::vector<double> errors;
      for (unsigned int N : {20, 40, 80})
        {
          set.n_cells = N;
          ChuteStartup1D model(law, set);
          model.advance_to(t);
          CHECK(model.time() == t);
          errors.push_back(max_error(model, [&](double z) { return newtonian_startup_velocity(set.geometry, rho, eta, z, t); }));
        }
      // Vertex-centred finite volumes with a half cell at the Neumann top are
      // second order; measured orders are 1.96–1.99.
      for (std::size_t k = 1; k < errors.size(); ++k)
        {
          const double order = std::log2(errors[k - 1] / errors[k]);
          INFO("t = " << t << " s, N = " << (20 << k) << ", max error = " << errors[k] << ", order = " << order);
          CHECK(order > 1.9);
          CHECK(order < 2.1);
        }
      // Measured 6.4e-6 u_steady at N = 80.
      CHECK(errors.back() < 1e-5 * u_steady);
    }
}

TEST_CASE("mu(I) layer started from a uniformly sheared state accelerates at g (sin - mu cos)", "[continuum][startup]")
{
  // u0 = u_Bagnold/2 has uniform I = I(θ)/2, hence τ = μ(I/2) P and the exact
  // initial acceleration g(sinθ − μ(I(θ)/2) cosθ) at every z > 0.
  const MuOfI                law = glass_beads();
  ChuteStartupOptions set = chute_24_degrees(80);
  set.relative_tolerance   = 1e-12; // δu over the step is only ~2e-6 u
  const BagnoldProfile       bagnold(law.parameters(), set.geometry);
  std::vector<double>        u0;
  for (unsigned int i = 0; i <= set.n_cells; ++i)
    u0.push_back(0.5 * bagnold.velocity(i * set.geometry.depth / set.n_cells));
  ChuteStartup1D model(law, set, u0);
  // The no-slip base is incompatible with a uniform acceleration, so a
  // diffusive boundary layer grows from it; at t = 1e-6 s it still shifts the
  // first node by 0.4 %, at t = 1e-7 s by 0.04 %. Measure at 1e-7 s.
  const double   t = 1e-7;
  model.advance_to(t);
  const double theta = set.geometry.angle;
  const double a     = set.geometry.gravity *
                   (std::sin(theta) - law.parameters().friction(0.5 * bagnold.inertial_number()) * std::cos(theta));
  const auto u = model.velocity();
  for (unsigned int i = 1; i <= set.n_cells; ++i)
    {
      const double z = model.nodes()[i];
      INFO("z/h = " << z / set.geometry.depth << ", acceleration " << (u[i] - u0[i]) / t << " vs " << a);
      // The discrete shear rate of the (1 − z/h)^{3/2} profile is off by 6 %
      // in the top cell (√ singularity), which shifts μ there: measured 6.6 %
      // at the top node. Interior nodes see only the smooth O(Δz²) error and
      // the base layer above: measured ≤ 4.2e-4.
      const double tol = z < 0.9 * set.geometry.depth ? 1e-3 : 0.1;
      CHECK((u[i] - u0[i]) / t == Approx(a).epsilon(tol));
    }
}

TEST_CASE("mu(I) start-up from rest reaches the Bagnold profile at order 3/2", "[continuum][startup][bagnold]")
{
  const MuOfI         law = glass_beads();
  std::vector<double> errors;
  double              u_h = 0.0;
  for (unsigned int N : {10, 20, 40, 80})
    {
      const ChuteStartupOptions set = chute_24_degrees(N);
      const BagnoldProfile       bagnold(law.parameters(), set.geometry);
      u_h = bagnold.surface_velocity();
      ChuteStartup1D model(law, set);
      model.advance_to(20.0);
      const auto u20 = model.velocity();
      model.advance_to(30.0);
      errors.push_back(max_error(model, [&](double z) { return bagnold.velocity(z); }));
      // Steady: the last 10 s change u by far less than the discretisation error.
      double change = 0.0;
      for (std::size_t i = 0; i < u20.size(); ++i)
        change = std::max(change, std::abs(model.velocity()[i] - u20[i]));
      CHECK(change < 1e-2 * errors.back());
    }
  // Steady face stresses are exact, so the error is the midpoint rule on
  // γ̇ ∝ sqrt(h − z), dominated by the top cell: O(Δz^{3/2}).
  for (std::size_t k = 1; k < errors.size(); ++k)
    {
      const double order = std::log2(errors[k - 1] / errors[k]);
      INFO("N = " << (10 << k) << ", max error = " << errors[k] / u_h << " u(h), order = " << order);
      CHECK(order > 1.35);
      CHECK(order < 1.65);
    }
  CHECK(errors.back() < 2e-4 * u_h); // measured 1.2e-4 u(h) at N = 80
}

TEST_CASE("below arctan mu_s the regularised layer only creeps at the smoothing rate", "[continuum][startup]")
{
  // Static lithostatic balance τ = tanθ P with Bercovier–Engelman gives
  // μ_s γ̇/sqrt(γ̇² + ε²) = tanθ (the rate part adds a relative 1e-4/sqrt(P[Pa])),
  // i.e. a uniform creep γ̇ = ε r/sqrt(1 − r²), r = tanθ/μ_s.
  const MuOfI  law = glass_beads();
  const double r   = 0.9;
  // Stiffest case of the suite: η ≈ μ_s P/ε ~ 1e4–1e5 Pa s, hλ up to ~1e6.
  for (unsigned int N : {20, 80, 320})
    {
      ChuteStartupOptions set = chute_24_degrees(N);
      set.geometry.angle       = std::atan(r * law.parameters().mu_s);
      ChuteStartup1D model(law, set);
      model.advance_to(5.0);
      const double creep = law.regularization().epsilon * r / std::sqrt(1 - r * r);
      const auto   u     = model.velocity();
      INFO("N = " << N << ", steps = " << model.statistics().steps);
      CHECK(u.back() == Approx(creep * set.geometry.depth).epsilon(1e-3));
      CHECK(u[N / 2] == Approx(creep * model.nodes()[N / 2]).epsilon(1e-3));
    }
}

TEST_CASE("just above arctan mu_s the slow near-plug flow still reaches the Bagnold profile", "[continuum][startup][bagnold]")
{
  // tan θ = 1.05 μ_s: I(θ) = 0.022 and η at the base ≈ 30 Pa s, versus ≈ 2 Pa s at 24°.
  const MuOfI          law = glass_beads();
  ChuteStartupOptions set = chute_24_degrees(80);
  set.geometry.angle       = std::atan(1.05 * law.parameters().mu_s);
  const BagnoldProfile bagnold(law.parameters(), set.geometry);
  ChuteStartup1D       model(law, set);
  model.advance_to(5.0);
  // Same grid error as at 24° (1.2e-4 u(h) at N = 80, measured 1.15e-4 here).
  CHECK(model.velocity().back() == Approx(bagnold.surface_velocity()).epsilon(5e-4));
}

TEST_CASE("Barker-Gray law: start-up reaches its own Bagnold profile in the regularised range", "[continuum][startup][barker-gray]")
{
  // θ = 21°: the plain law gives I(θ) = 0.0043 < I_1^N = 0.019, where the
  // regularised friction sqrt(α/ln(A/I)) = tan θ gives I = A exp(−α/tan²θ)
  // = 0.0085 instead, twice the plain surface velocity. At 24° (I = 0.093
  // > I_1^N) both laws have the same steady state.
  Regularization reg;
  reg.type    = RegularizationType::barker_gray;
  reg.eta_max = 1e4; // ≫ the flowing η ≈ 2–20 Pa s: the cap only acts at rest
  const MuOfI law(MuOfIParameters{}, reg);
  for (double theta_deg : {21.0, 24.0})
    {
      ChuteStartupOptions set = chute_24_degrees(40);
      set.geometry.angle       = theta_deg * M_PI / 180;
      const BagnoldProfile regularised(law, set.geometry), plain(law.parameters(), set.geometry);
      ChuteStartup1D       model(law, set);
      model.advance_to(30.0);
      INFO("theta = " << theta_deg << ", u(h) = " << model.velocity().back() << ", regularised Bagnold "
                      << regularised.surface_velocity() << ", plain " << plain.surface_velocity());
      // Grid error at N = 40 is 3.4e-4 u(h) (table above); allow 1e-3.
      CHECK(model.velocity().back() == Approx(regularised.surface_velocity()).epsilon(1e-3));
      if (theta_deg == 21.0) // the check can tell the two laws apart
        CHECK(regularised.surface_velocity() > 1.5 * plain.surface_velocity());
    }
}

TEST_CASE("chute start-up rejects bad settings", "[continuum][startup]")
{
  const Newtonian      law(1.0);
  ChuteStartupOptions set;
  set.n_cells = 1;
  CHECK_THROWS_AS(ChuteStartup1D(law, set), InputError);
  set.n_cells = 10;
  CHECK_THROWS_AS(ChuteStartup1D(law, set, std::vector<double>(5, 0.0)), InputError);
  ChuteStartup1D model(law, set);
  model.advance_to(1e-3);
  CHECK_THROWS_AS(model.advance_to(0.0), InputError);
}


