// Koch–Hill gas drag (see the header for the correlation and its sources).
#include <granular/core/errors.h>
#include <granular/fluidization/koch_hill.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace granular::fluidization
{
  namespace
  {
    void check_solid_fraction(double phi)
    {
      if (!(phi >= 0 && phi < 1))
        throw InputError("Koch-Hill drag: solid fraction must lie in [0, 1), got " + std::to_string(phi));
    }
  } // namespace

  double koch_hill_f0(double phi)
  {
    check_solid_fraction(phi);
    if (phi >= 0.4)
      return 10 * phi / std::pow(1 - phi, 3);
    // φ ln φ → 0 as φ → 0; written so that φ = 0 gives exactly 1.
    const double phi_log_phi = phi > 0 ? phi * std::log(phi) : 0.0;
    return (1 + 3 * std::sqrt(phi / 2) + 135.0 / 64.0 * phi_log_phi + 16.14 * phi) /
           (1 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi);
  }

  double koch_hill_f3(double phi)
  {
    check_solid_fraction(phi);
    return 0.0673 + 0.212 * phi + 0.0232 / std::pow(1 - phi, 5);
  }

  DragCoefficients koch_hill_coefficients(double d, double phi, const GasProperties &gas)
  {
    check_solid_fraction(phi);
    if (!(d > 0) || !(gas.viscosity > 0) || !(gas.density >= 0))
      throw InputError("Koch-Hill drag: diameter and gas viscosity must be > 0, gas density >= 0");
    const double eps    = 1 - phi;
    const double stokes = 18 * gas.viscosity * eps * eps / (d * d);
    // Re = ε ρ_f |w| d / μ_f  →  ½ F3 Re = ½ F3 ε ρ_f d / μ_f · |w|.
    return {stokes * koch_hill_f0(phi), stokes * 0.5 * koch_hill_f3(phi) * eps * gas.density * d / gas.viscosity};
  }

  double koch_hill_drag_per_volume(double d, double phi, double w, const GasProperties &gas)
  {
    const DragCoefficients c = koch_hill_coefficients(d, phi, gas);
    return (c.a + c.b * std::abs(w)) * w;
  }

  double minimum_fluidization_velocity(double d, double rho_p, double phi, double g, const GasProperties &gas)
  {
    const DragCoefficients c = koch_hill_coefficients(d, phi, gas);
    if (!(rho_p > gas.density) || !(g > 0))
      throw InputError("minimum fluidization velocity: particle density must exceed the gas density, g > 0");
    // (a + b w) w = (ρ_p − ρ_f) g with the interstitial slip w = U/ε.
    const double weight = (rho_p - gas.density) * g;
    const double w      = c.b > 0 ? 2 * weight / (c.a + std::sqrt(c.a * c.a + 4 * c.b * weight)) : weight / c.a;
    return w * (1 - phi);
  }

  double gas_support_fraction(double d, double rho_p, double phi, double g, double U, const GasProperties &gas)
  {
    if (!(U >= 0))
      throw InputError("gas support: superficial gas velocity must be >= 0 [m/s], got " + std::to_string(U));
    if (!(rho_p > gas.density) || !(g > 0))
      throw InputError("gas support: particle density must exceed the gas density, g > 0");
    // Carried, per particle volume: the gas' hydrostatic buoyancy ρ_f g, the
    // drag f/V, and the share of the gas' driving pressure gradient that the
    // grains feel as well (−V ∇p). The gas' momentum balance in the pores,
    // ε ∇p = φ f/V, makes that share φ/ε f/V, so the grains get f/(ε V) in
    // all, the same force the DEM's mean-field gas puts on each grain (and
    // the pressure drop of Carman–Kozeny for a packed bed).
    const double eps     = 1 - phi;
    const double carried = gas.density * g + koch_hill_drag_per_volume(d, phi, U / eps, gas) / eps;
    return std::min(1.0, carried / (rho_p * g));
  }
} // namespace granular::fluidization
