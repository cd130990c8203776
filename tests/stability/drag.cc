// Interphase drag in the layered dispersion relation (layered_system.h):
// the Darcy limit, inviscid layers with drag and inertia in closed form,
// the equivalence of drag to an added inertia at the root, and the
// continuity of the drag-free and viscous limits.
#include <granular/core/errors.h>
#include <granular/stability/layered_system.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::stability;

namespace
{
  // The thesis' box: 100 mm of each medium between free-slip walls.
  LayeredProblem bed(double eta, double beta_H, double beta_L, Inertia inertia)
  {
    TwoMedia m;
    m.eta_H = m.eta_L = eta;
    return {m, Layer{0.1, Wall::free_slip, beta_H}, Layer{0.1, Wall::free_slip, beta_L}, inertia};
  }

  double coth(double x) { return 1.0 / std::tanh(x); }
} // namespace

TEST_CASE("Two inviscid layers with drag and no inertia give the Darcy limit")
{
  for (double K : {1.0, 20.0, 94.2, 1e3})
    for (double h_L : {0.005, 0.1, 10.0})
      {
        auto p            = bed(0.0, 2.0e4, 7.0e3, Inertia::creeping_flow);
        p.light.thickness = h_L;
        const double dw   = p.media.density_difference() * p.media.g;
        const double n    = dw * K / (2.0e4 * coth(K * 0.1) + 7.0e3 * coth(K * h_L));
        CHECK(growth_rate_darcy(p, K) == Approx(n).epsilon(1e-14));
        CHECK(growth_rate_layered(p, K) == Approx(n).epsilon(1e-10));
      }
}

TEST_CASE("Inviscid layers with drag and inertia solve the quadratic of the coth formula")
{
  // (ρ_H coth K h_H + ρ_L coth K h_L) n² + (β_H coth K h_H + β_L coth K h_L) n = φΔρ g K
  for (double K : {5.0, 94.2, 600.0})
    {
      auto         p  = bed(0.0, 1.5e4, 4.0e3, Inertia::included);
      const auto  &m  = p.media;
      const double cH = coth(K * 0.1), cL = coth(K * 0.1);
      const double a  = m.bulk_density_H() * cH + m.bulk_density_L() * cL;
      const double b  = 1.5e4 * cH + 4.0e3 * cL;
      const double c  = -m.density_difference() * m.g * K;
      const double n  = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
      CHECK(growth_rate_layered(p, K) == Approx(n).epsilon(1e-10));
    }
}

TEST_CASE("With inertia, drag acts as the added density beta/n at the root")
{
  // At its growth rate n*, a layer of bulk density ρ and drag β responds as
  // one of density ρ + β/n* without drag. A drag-free problem with those
  // densities and the same driving weight φΔρ g must therefore have the
  // same root: an independent check through the tested drag-free solver.
  for (double eta : {0.29, 1.95, 30.0})
    for (double K : {31.4, 94.2, 314.0})
      {
        const auto   with_drag = bed(eta, 1.2e4, 3.0e3, Inertia::included);
        const double n         = growth_rate_layered(with_drag, K);
        REQUIRE(n > 0);
        auto equivalent        = bed(eta, 0.0, 0.0, Inertia::included);
        auto &m                = equivalent.media;
        const double dw        = with_drag.media.density_difference() * with_drag.media.g;
        m.phi                  = 1.0;
        m.rho_H                = with_drag.media.bulk_density_H() + 1.2e4 / n;
        m.rho_L                = with_drag.media.bulk_density_L() + 3.0e3 / n;
        m.g                    = dw / (m.rho_H - m.rho_L);
        CHECK(growth_rate_layered(equivalent, K) == Approx(n).epsilon(1e-9));
      }
}

TEST_CASE("Drag slows the growth, and vanishing drag recovers the drag-free relation")
{
  const double K = 94.2;
  for (Inertia inertia : {Inertia::included, Inertia::creeping_flow})
    {
      const double free_n = growth_rate_layered(bed(1.95, 0, 0, inertia), K);
      CHECK(growth_rate_layered(bed(1.95, 1e-9, 1e-9, inertia), K) == Approx(free_n).epsilon(1e-10));
      double last = free_n;
      for (double beta : {1e2, 1e3, 1e4, 1e5})
        {
          const double n = growth_rate_layered(bed(1.95, beta, beta, inertia), K);
          CHECK(n < last);
          last = n;
        }
    }
}

TEST_CASE("A nearly inviscid bed with drag approaches the Darcy limit")
{
  // The viscous boundary layers are sqrt(η/β) = 1e-5 m thick; their
  // correction to the Darcy rate is of order K sqrt(η/β) ~ 1e-3 here.
  const double K   = 94.2;
  const auto   p   = bed(1e-6, 1e4, 1e4, Inertia::creeping_flow);
  const double n_d = growth_rate_darcy(p, K);
  CHECK(std::abs(growth_rate_layered(p, K) / n_d - 1) < 3e-3);
}

TEST_CASE("Drag alone selects no wavelength; with viscosity a fastest mode appears")
{
  const auto darcy  = bed(0.0, 1e4, 1e4, Inertia::creeping_flow);
  const auto stokes = bed(1.95, 1e4, 1e4, Inertia::creeping_flow);
  // n/K tends to φΔρg/(β_H + β_L) from below: the shortest mode grows fastest.
  const double slope = darcy.media.density_difference() * darcy.media.g / 2e4;
  double last_darcy = 0, peak = 0, K_peak = 0;
  for (double K = 5; K < 5e3; K *= 1.2)
    {
      const double n = growth_rate_layered(darcy, K);
      CHECK(n / K >= last_darcy * (1 - 1e-10)); // even n/K grows (to the root finder's tolerance once coth K h = 1)
      CHECK(n / K <= slope * (1 + 1e-10));
      last_darcy = n / K;
      const double s = growth_rate_layered(stokes, K);
      if (s > peak)
        peak = s, K_peak = K;
    }
  // Viscosity damps the short modes (η K² against β): an interior maximum
  // near K ~ sqrt(β/η) = 72 1/m.
  CHECK(K_peak > 20);
  CHECK(K_peak < 400);
}

TEST_CASE("Bad drag input gives a clear InputError")
{
  using granular::InputError;
  CHECK_THROWS_AS(growth_rate_layered(bed(1.95, -1, 0, Inertia::included), 94.2), InputError);
  CHECK_THROWS_AS(growth_rate_layered(bed(1.95, NAN, 0, Inertia::included), 94.2), InputError);
  CHECK_THROWS_AS(growth_rate_darcy(bed(0.0, 1e4, 0, Inertia::creeping_flow), 94.2), InputError);
  CHECK_THROWS_AS(growth_rate_layered(bed(0.0, 1e4, 0, Inertia::creeping_flow), 94.2), InputError);
}

TEST_CASE("Anisotropic drag: the Darcy limit with sqrt(beta_x beta_z) and the stretched exponent")
{
  for (double K : {5.0, 94.2, 600.0})
    {
      auto p = bed(0.0, 4.0e3, 2.0e3, Inertia::creeping_flow);
      p.heavy.vertical_drag = 1.6e4; // 4 times the lateral: s = 2K
      p.light.vertical_drag = 2.0e3; // isotropic
      const double dw = p.media.density_difference() * p.media.g;
      const double n  = dw * K / (8.0e3 * coth(2 * K * 0.1) + 2.0e3 * coth(K * 0.1));
      CHECK(growth_rate_darcy(p, K) == Approx(n).epsilon(1e-14));
      CHECK(growth_rate_layered(p, K) == Approx(n).epsilon(1e-10));
    }
}

TEST_CASE("Anisotropic drag is continuous with the isotropic relation and tends to its Darcy limit")
{
  for (Inertia inertia : {Inertia::included, Inertia::creeping_flow})
    for (double K : {31.4, 94.2, 314.0})
      {
        // Complex exponents (β_z ≫ β_x) and the quadratic's real roots alike.
        auto nearly = bed(1.95, 5.0e3, 5.0e3, inertia);
        nearly.heavy.vertical_drag = nearly.light.vertical_drag = 5.0e3 * (1 + 1e-9);
        CHECK(growth_rate_layered(nearly, K) == Approx(growth_rate_layered(bed(1.95, 5e3, 5e3, inertia), K)).epsilon(1e-7));
      }
  // Both of the quadratic's branches: β_z above β_x (complex s for the
  // thesis' η K²) and below; with η → 0 each tends to its Darcy limit.
  for (double ratio : {6.0, 0.3})
    {
      // The boundary layers' correction falls as sqrt(η): 3.6e-3 and 8e-4
      // at η = 1e-6 Pa s for the two ratios, ten times less at 1e-8.
      auto p = bed(1e-8, 4.0e3, 4.0e3, Inertia::creeping_flow);
      p.heavy.vertical_drag = p.light.vertical_drag = 4.0e3 * ratio;
      CHECK(std::abs(growth_rate_layered(p, 94.2) / growth_rate_darcy(p, 94.2) - 1) < 1e-3);
    }
}

TEST_CASE("Drag along gravity slows the growth more than the same drag across it")
{
  // Both directions matter to an interface mode; in the box's cells the
  // vertical motion dominates near the interface.
  const double K = 94.2;
  auto along  = bed(0.29, 0.0, 0.0, Inertia::included);
  auto across = along;
  along.heavy.vertical_drag = along.light.vertical_drag = 5e3;
  across.heavy.drag = across.light.drag = 5e3;
  across.heavy.vertical_drag = across.light.vertical_drag = 0.0;
  const double free_n = growth_rate_layered(bed(0.29, 0, 0, Inertia::included), K);
  const double both_n = growth_rate_layered(bed(0.29, 5e3, 5e3, Inertia::included), K);
  CHECK(growth_rate_layered(along, K) < free_n);
  CHECK(growth_rate_layered(across, K) < free_n);
  CHECK(growth_rate_layered(along, K) > both_n);
  CHECK(growth_rate_layered(across, K) > both_n);
}
