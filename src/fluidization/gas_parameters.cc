// The shared gas-and-vibration entries of subsection "Fluidization".
#include <granular/core/errors.h>
#include <granular/fluidization/gas_parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>

namespace granular::fluidization
{
  namespace Patterns = dealii::Patterns;

  std::string to_string(const GasFlow flow)
  {
    return flow == GasFlow::darcy ? "darcy" : "columns";
  }

  void GasParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Fluidization");
    prm.declare_entry("Superficial velocity", "1.13", Patterns::Double(0, 100),
                      "[m/s] Upward gas volume flux per bed area U through the floor (thesis: 1.13 m/s; 0: no "
                      "gas).");
    prm.declare_entry("Superficial velocity over U_mf", "0", Patterns::Double(0, 100),
                      "[-] > 0: U is this times the heavy medium's minimum fluidization velocity U_mf (Koch-Hill, "
                      "at the heavy medium's solid fraction) instead of Superficial velocity (the thesis' U = "
                      "1.13 m/s is 0.95 U_mf of its heavy medium at phi = 0.6; a 2D DEM bed of disks packs "
                      "denser, so its U_mf differs).");
    prm.declare_entry("Gas density", "1.2", Patterns::Double(0, 1e4), "[kg/m^3] rho_f (air: 1.2).");
    prm.declare_entry("Gas viscosity", "1.8e-5", Patterns::Double(1e-9, 1e3), "[Pa s] eta_f (air: 1.8e-5).");
    prm.declare_entry("Gas flow", "columns", Patterns::Selection("columns|darcy"),
                      "[-] columns: the gas flows straight up every column at the flux U, whatever the grains "
                      "do; darcy: a gas-pressure solve with the grains' Koch-Hill permeability, so that the gas "
                      "may cross between columns and channel through the more permeable medium.");
    prm.declare_entry("Vibration amplitude", "0", Patterns::Double(0, 1),
                      "[m] A of the container's vertical vibration A sin(2 pi f t) (thesis: 1 mm); 0: none. In "
                      "the container's frame the grains feel rho A (2 pi f)^2 sin(2 pi f t) upward on their whole "
                      "density; the gas enters through the moving floor at U relative to it.");
    prm.declare_entry("Vibration frequency", "10", Patterns::Double(0, 1e4),
                      "[Hz] f of the vibration (thesis: 10 Hz); > 0 when Vibration amplitude > 0.");
    prm.leave_subsection();
  }

  void GasParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Fluidization");
    superficial_velocity = prm.get_double("Superficial velocity");
    velocity_over_umf    = prm.get_double("Superficial velocity over U_mf");
    gas.density          = prm.get_double("Gas density");
    gas.viscosity        = prm.get_double("Gas viscosity");
    flow                 = prm.get("Gas flow") == "darcy" ? GasFlow::darcy : GasFlow::columns;
    vibration_amplitude  = prm.get_double("Vibration amplitude");
    vibration_frequency  = prm.get_double("Vibration frequency");
    prm.leave_subsection();
    if (vibration_amplitude > 0 && !(vibration_frequency > 0))
      throw InputError("Fluidization/Vibration frequency: must be > 0 Hz when Vibration amplitude > 0 (" +
                       std::to_string(vibration_amplitude) + " m), got " + std::to_string(vibration_frequency));
  }

  double GasParameters::resolved_superficial_velocity(const double heavy_diameter,
                                                      const double heavy_particle_density,
                                                      const double heavy_solid_fraction,
                                                      const double gravity) const
  {
    if (!(velocity_over_umf > 0))
      return superficial_velocity;
    // The grains feel the gas' pressure gradient too, so the gas carries
    // their weight at the drag's U_mf for gravity g ε (koch_hill.h).
    return velocity_over_umf * minimum_fluidization_velocity(heavy_diameter, heavy_particle_density,
                                                             heavy_solid_fraction,
                                                             gravity * (1 - heavy_solid_fraction), gas);
  }

  double GasParameters::vibration_acceleration_ratio(const double gravity) const
  {
    return vibration_amplitude * std::pow(2 * M_PI * vibration_frequency, 2) / gravity;
  }
} // namespace granular::fluidization
