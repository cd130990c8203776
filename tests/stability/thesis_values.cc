// The thesis' own numbers (ch. 6; docs/theory/stability.md).
#include <granular/stability/closed_form.h>
#include <granular/stability/inversion.h>
#include <granular/stability/viscosity_correlation.h>
#include <granular/stability/wavenumbers.h>
#include <granular/stability/yield_criterion.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::stability;

namespace
{
  TwoMedia thesis_bed(double eta = 1.95)
  {
    TwoMedia m;
    m.rho_H = 6000;
    m.rho_L = 2500;
    m.phi   = 0.6;
    m.eta_H = m.eta_L = eta;
    m.g     = 9.81;
    return m;
  }
} // namespace

TEST_CASE("Eq. 6.12 gives the thesis' characteristic wavelength for eta = 1.95 Pa s")
{
  // Thesis: lambda_c = 66.7 mm measured; Eq. 6.12 with eta = 1.95 gives ~66 mm.
  const double lambda = characteristic_wavelength_simplified(thesis_bed());
  CHECK(lambda == Approx(0.0660).epsilon(0.01));
  // Eq. 6.12 and the maximum of Eq. 6.10 are the same mode.
  CHECK(2 * M_PI / characteristic_wavenumber_simplified(thesis_bed()) ==
        Approx(lambda).epsilon(1e-12));
}

TEST_CASE("Inverting Eq. 6.12 recovers the thesis viscosity")
{
  // The thesis quotes eta = 1.95 Pa s from lambda_c = 66.7 mm; Eq. 6.12 gives
  // 1.98 Pa s for 66.7 mm (1.95 corresponds to 66.0 mm): 2 % covers the
  // rounding of the quoted figures.
  const double eta = viscosity_from_wavelength(thesis_bed(), 0.0667);
  CHECK(eta == Approx(1.95).epsilon(0.02));
  // Round trip is exact.
  CHECK(characteristic_wavelength_simplified(thesis_bed(eta)) == Approx(0.0667).epsilon(1e-12));
}

TEST_CASE("Eq. 6.8 at the thesis' k_c gives ~12.5 1/s, not the measured 1.67 1/s")
{
  const double K = angular_from_per_mm(0.015);
  const double n = growth_rate_closed_form(thesis_bed(), K);
  // 12.49 is not the code's output copied in: it is where Eq. 6.8-6.9,
  // typed here from the thesis for the bed above (equal viscosities eta,
  // bulk densities phi rho), changes sign, so F brackets 12.49 +- 0.5 %.
  const double phi = 0.6, rho_H = 6000, rho_L = 2500, eta = 1.95, g = 9.81;
  auto F = [&](double s) {
    const double a = eta * K + std::sqrt(eta * eta * K * K + phi * rho_L * s * eta);
    const double b = eta * K + std::sqrt(eta * eta * K * K + phi * rho_H * s * eta);
    return phi * (rho_H + rho_L) * s * s - g * phi * (rho_H - rho_L) * K + 4 * s * K * a * b / (a + b);
  };
  CHECK(F(12.49 * 0.995) < 0);
  CHECK(F(12.49 * 1.005) > 0);
  CHECK(n == Approx(12.49).epsilon(0.005));
  CHECK(std::abs(F(n)) < 1e-9 * g * phi * (rho_H - rho_L) * K); // the code's root is a root of it
  CHECK(n > 5 * 1.67); // the inconsistency (docs/theory/stability.md)
}

TEST_CASE("Corrected Eq. 6.11 and Eq. 6.10 agree at the fastest mode")
{
  const TwoMedia m  = thesis_bed();
  const double   Kc = characteristic_wavenumber_simplified(m);
  const double   nc = growth_rate_simplified(m, Kc);
  CHECK(characteristic_wavenumber_from_growth_rate(m, nc) == Approx(Kc).epsilon(1e-12));
  // Kc is the maximum of Eq. 6.10.
  CHECK(growth_rate_simplified(m, Kc * 1.01) < nc);
  CHECK(growth_rate_simplified(m, Kc * 0.99) < nc);
}

TEST_CASE("Two-parameter calibration (eta, g_eff) reproduces lambda_c and n(k_c)")
{
  const double lambda_c = 1.0 / 0.015e3; // 66.7 mm: thesis k_c = 0.015 1/mm, lambda = 1/k
  const double n_c      = 1.67;          // thesis CFD-DEM growth rate
  const auto   cal      = calibrate_viscosity_and_gravity(thesis_bed(), lambda_c, n_c);
  CHECK(cal.check.K == Approx(2 * M_PI / lambda_c).epsilon(1e-7));
  CHECK(cal.check.n == Approx(n_c).epsilon(1e-9));
  // The gas must carry most of the weight: g_eff well below 9.81 m/s^2.
  CHECK(cal.g_eff < 9.81);
  CHECK(cal.g_eff > 0);
  CHECK(cal.eta > 0);
}

TEST_CASE("Calibration is exact for unequal viscosities too")
{
  TwoMedia m = thesis_bed();
  m.eta_L    = 0.3 * m.eta_H;
  const auto cal = calibrate_viscosity_and_gravity(m, 0.1, 1.45);
  CHECK(cal.check.K == Approx(2 * M_PI / 0.1).epsilon(1e-7));
  CHECK(cal.check.n == Approx(1.45).epsilon(1e-9));
}

TEST_CASE("Colafigli correlation gives the thesis' 1.25 Pa s")
{
  CHECK(ColafigliCorrelation{}.viscosity(1.67, 0.6) == Approx(1.25).epsilon(0.005));
}

TEST_CASE("Yield parameter and critical pressure are consistent")
{
  YieldInput in;
  const double Pc = critical_pressure(in);
  CHECK(yield_parameter(in, Pc) == Approx(in.Y_c).epsilon(1e-14));
  CHECK(fingering_predicted(in, 0.9 * Pc));
  CHECK_FALSE(fingering_predicted(in, 1.1 * Pc));
  // Hand value: (6000-2500)*0.6*9.81*0.0667/(0.38*15.7)
  CHECK(Pc == Approx(3500 * 0.6 * 9.81 * 0.0667 / (0.38 * 15.7)).epsilon(1e-14));
  CHECK(yield_parameter(in, 0.0) == Approx(std::numeric_limits<double>::infinity()));
}
