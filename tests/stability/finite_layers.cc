// Finite layers between walls (docs/theory/stability.md, row 3), with inertia and in creeping flow.
#include <granular/stability/closed_form.h>
#include <granular/stability/layered_system.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::stability;

namespace
{
  LayeredProblem boxed(double h, Wall wall, Inertia inertia, double eta = 1.95)
  {
    TwoMedia m;
    m.eta_H = m.eta_L = eta;
    return {m, Layer{h, wall}, Layer{h, wall}, inertia};
  }
} // namespace

TEST_CASE("Thick layers (K h >> 100) reduce to the semi-infinite relation")
{
  for (Wall wall : {Wall::no_slip, Wall::free_slip})
    for (double K : {94.2, 1e3, 1e5})
      {
        auto p = boxed(1e4 / K, wall, Inertia::included);
        CHECK(growth_rate_layered(p, K) ==
              Approx(growth_rate_closed_form(p.media, K)).epsilon(1e-10));
        p.heavy.thickness = p.light.thickness = 1e8 / K; // no overflow either
        CHECK(growth_rate_layered(p, K) ==
              Approx(growth_rate_closed_form(p.media, K)).epsilon(1e-10));
      }
}

TEST_CASE("Thin layers (K h << 1) follow lubrication theory")
{
  // Two equal layers of thickness h and viscosity eta between no-slip walls:
  // lubrication gives n = phi (rho_H - rho_L) g K^2 h^3 / (24 eta), with
  // relative corrections O((K h)^2).
  for (double Kh : {1e-4, 1e-3, 1e-2})
    {
      const double K = 94.2, h = Kh / K;
      auto         p = boxed(h, Wall::no_slip, Inertia::creeping_flow);
      const double lubrication =
        p.media.density_difference() * p.media.g * K * K * h * h * h / (24 * p.media.eta_H);
      const double n = growth_rate_layered(p, K);
      INFO("K h = " << Kh << ": n = " << n << ", lubrication = " << lubrication);
      CHECK(n == Approx(lubrication).epsilon(10 * Kh * Kh + 1e-9));
      // With inertia the thin layer is viscously dominated: same rate.
      p.inertia = Inertia::included;
      CHECK(growth_rate_layered(p, K) == Approx(lubrication).epsilon(10 * Kh * Kh + 1e-6));
    }
}

TEST_CASE("Growth rate is continuous across the basis regimes")
{
  // The modes switch form at K h = 1 and (m - K) h = 1; the physics must not.
  const double K = 94.2;
  for (Wall wall : {Wall::no_slip, Wall::free_slip})
    for (double eta : {1e-3, 1.95, 1e3})
      for (double Kh : {1.0, 0.3})
        {
          auto         below = boxed(Kh * (1 - 1e-9) / K, wall, Inertia::included, eta);
          auto         above = boxed(Kh * (1 + 1e-9) / K, wall, Inertia::included, eta);
          const double a = growth_rate_layered(below, K), b = growth_rate_layered(above, K);
          INFO("eta " << eta << " Kh " << Kh << ": " << a << " vs " << b);
          CHECK(a == Approx(b).epsilon(1e-7));
        }
}

TEST_CASE("Walls slow the growth; no-slip more than free-slip")
{
  const double K = 94.2, h = 0.1;
  const double free_rate = growth_rate_layered(boxed(h, Wall::free_slip, Inertia::included), K);
  const double no_slip   = growth_rate_layered(boxed(h, Wall::no_slip, Inertia::included), K);
  const double open      = growth_rate_closed_form(boxed(h, Wall::no_slip, Inertia::included).media, K);
  CHECK(no_slip < free_rate);
  CHECK(free_rate < open);
}

TEST_CASE("Finite inviscid layers follow the coth formula")
{
  // n^2 = g K phi (rho_H - rho_L) / (phi rho_H coth(K h_H) + phi rho_L coth(K h_L))
  auto         p  = boxed(0.02, Wall::free_slip, Inertia::included, 0.0);
  p.light.thickness = 0.05;
  const double K  = 94.2;
  const auto  &m  = p.media;
  const double n2 = m.g * K * m.density_difference() /
                    (m.bulk_density_H() / std::tanh(K * 0.02) + m.bulk_density_L() / std::tanh(K * 0.05));
  CHECK(growth_rate_layered(p, K) == Approx(std::sqrt(n2)).epsilon(1e-10));
}

TEST_CASE("Creeping limit of the finite system matches the inertial one at high viscosity")
{
  const double K = 94.2;
  for (Wall wall : {Wall::no_slip, Wall::free_slip})
    {
      auto         inertial = boxed(0.05, wall, Inertia::included, 1e5);
      auto         creeping = boxed(0.05, wall, Inertia::creeping_flow, 1e5);
      CHECK(growth_rate_layered(inertial, K) ==
            Approx(growth_rate_layered(creeping, K)).epsilon(1e-8));
    }
}

TEST_CASE("Finite layers stay finite and bounded over the whole parameter range")
{
  // K over nine decades, viscosities from nearly inviscid to 1e6 Pa s,
  // viscosity ratios 1e-6..1e6, both wall types, thin to thick layers:
  // never NaN, always 0 < n <= the semi-infinite rate (walls only slow
  // the growth) <= sqrt(A g K).
  for (double eta : {1e-9, 1.95, 1e6})
    for (double ratio : {1e-6, 1.0, 1e6})
      for (Wall wall : {Wall::no_slip, Wall::free_slip})
        for (double K = 1e-3; K <= 1e6; K *= 100)
          for (double h : {1e-3, 0.1, 10.0})
            {
              auto p        = boxed(h, wall, Inertia::included, eta);
              p.media.eta_L = eta * ratio;
              const double n = growth_rate_layered(p, K);
              INFO("eta " << eta << " ratio " << ratio << " K " << K << " h " << h << ": n = " << n);
              REQUIRE(std::isfinite(n));
              CHECK(n > 0);
              CHECK(n <= growth_rate_closed_form(p.media, K) * (1 + 1e-9));
            }
}
