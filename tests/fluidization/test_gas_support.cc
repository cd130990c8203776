// The continuum's gas support (fluidization/koch_hill.h): how much of a
// resting bed's weight an upward gas flow carries.
#include <granular/core/errors.h>
#include <granular/fluidization/koch_hill.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::fluidization;

TEST_CASE("gas support: a packed bed's pressure drop is Carman-Kozeny's at small Re", "[fluidization]")
{
  // Carman-Kozeny: dp/dz = 180 mu phi^2 U / (eps^3 d^2) over the bed; what
  // the grains carry per bed volume is phi (s rho_p - rho_f) g. At U = 1 mm/s
  // Re = 0.07 and the inertial term of Koch-Hill is 1e-3 of the viscous one
  // (measured 0.97e-3 at phi 0.6, d 1.16 mm): tolerance 2e-3.
  const GasProperties air;
  const double        g = 9.81, d = 1.16e-3, rho = 6000, U = 1e-3;
  for (const double phi : {0.45, 0.6, 0.65})
    {
      const double eps   = 1 - phi;
      const double s     = gas_support_fraction(d, rho, phi, g, U, air);
      const double ck    = 180 * air.viscosity * phi * phi * U / (eps * eps * eps * d * d);
      const double carry = phi * (s * rho - air.density) * g;
      INFO("phi = " << phi << ": support " << s);
      CHECK(carry == Approx(ck).epsilon(2e-3));
    }
}

TEST_CASE("gas support: the whole weight is carried at U_mf and beyond, less below", "[fluidization]")
{
  // U_mf of this model: drag / eps balances the buoyant weight, i.e. the
  // drag alone carries eps of it (the value the DEM's gas uses too).
  const GasProperties air;
  const double        g = 9.81;
  struct Medium
  {
    double d, rho;
  };
  for (const Medium m : {Medium{1.70e-3, 2500}, Medium{1.16e-3, 6000}})
    for (const double phi : {0.6, 0.648})
      {
        const double U_mf = minimum_fluidization_velocity(m.d, m.rho, phi, g * (1 - phi), air);
        INFO("d = " << m.d << ", phi = " << phi << ": U_mf = " << U_mf);
        CHECK(gas_support_fraction(m.d, m.rho, phi, g, U_mf, air) == Approx(1).epsilon(1e-12));
        CHECK(gas_support_fraction(m.d, m.rho, phi, g, 2 * U_mf, air) == 1.0);
        const double below = gas_support_fraction(m.d, m.rho, phi, g, 0.5 * U_mf, air);
        CHECK(below > 0.3);
        CHECK(below < 0.5); // the inertial term makes the drag grow faster than U
      }
  // The thesis' U = 1.13 m/s is just below U_mf of its heavy medium at
  // phi = 0.6 and above that of the light one: the light layer is fluidized.
  CHECK(gas_support_fraction(1.16e-3, 6000, 0.6, g, 1.13, air) < 1);
  CHECK(gas_support_fraction(1.16e-3, 6000, 0.6, g, 1.13, air) > 0.9);
  CHECK(gas_support_fraction(1.70e-3, 2500, 0.6, g, 1.13, air) == 1.0);
  CHECK_THROWS_AS(gas_support_fraction(1e-3, 2500, 0.6, g, -1, air), InputError);
}
