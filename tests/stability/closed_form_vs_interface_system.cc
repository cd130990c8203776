// The closed form (Eq. 6.8) against the direct solution of the four
// interface conditions (docs/theory/stability.md, rows 1 and 2): independent derivations of the same root.
#include <granular/stability/closed_form.h>
#include <granular/stability/layered_system.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::stability;

namespace
{
  TwoMedia media(double eta_H, double eta_L, double rho_H = 6000, double rho_L = 2500)
  {
    TwoMedia m;
    m.rho_H = rho_H;
    m.rho_L = rho_L;
    m.eta_H = eta_H;
    m.eta_L = eta_L;
    return m;
  }

  void check_agreement(const TwoMedia &m, double K, double tol = 1e-10)
  {
    const double a = growth_rate_closed_form(m, K);
    const double b = growth_rate_interface_system(m, K);
    INFO("eta_H = " << m.eta_H << ", eta_L = " << m.eta_L << ", K = " << K << ": closed " << a
                    << ", system " << b);
    REQUIRE(std::isfinite(a));
    REQUIRE(a > 0);
    CHECK(std::abs(a - b) <= tol * a);
  }
} // namespace

TEST_CASE("Closed form and 4x4 interface system agree to 1e-10")
{
  for (double K : {1e-3, 1.0, 30.0, 94.2, 300.0, 1e4, 1e6})
    for (auto [eH, eL] : {std::pair{1.95, 1.95}, {1.95, 0.5}, {0.1, 3.0}, {10.0, 10.0}, {1e-3, 1e-3}})
      check_agreement(media(eH, eL), K);
}

TEST_CASE("Agreement for viscosity ratios 1e-6 to 1e6")
{
  for (double ratio : {1e-6, 1e-3, 1.0, 1e3, 1e6})
    for (double K : {1.0, 94.2, 1e4})
      check_agreement(media(1.0, ratio), K);
}

TEST_CASE("Agreement for Atwood numbers near 0 and near 1")
{
  for (double rho_L : {5999.999, 5990.0, 1.0, 1e-3})
    for (double K : {1.0, 94.2, 1e4})
      check_agreement(media(1.95, 1.95, 6000, rho_L), K);
}
