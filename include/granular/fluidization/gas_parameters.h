#ifndef granular_fluidization_gas_parameters_h
#define granular_fluidization_gas_parameters_h

/**
 * @file
 * The fluidized bed's gas and the container's vibration, as both the
 * continuum (rayleigh_taylor) and the DEM (dem_fingering) read them: one
 * declaration, one set of names, ranges and defaults, in subsection
 * "Fluidization" of either scene's file.
 *
 *   subsection Fluidization
 *     set Superficial velocity           = 1.13    # [m/s] gas volume flux per bed area through the floor
 *     set Superficial velocity over U_mf = 0       # > 0: U = this x U_mf of the heavy medium instead
 *     set Gas density                    = 1.2     # [kg/m^3]
 *     set Gas viscosity                  = 1.8e-5  # [Pa s]
 *     set Gas flow                       = columns # columns | darcy
 *     set Vibration amplitude            = 0       # [m] A of the floor's A sin(2 pi f t); 0: none
 *     set Vibration frequency            = 10      # [Hz]
 *   end
 *
 * Gas flow: `columns` sends the gas straight up every column at the base
 * state's flux whatever the grains do; `darcy` solves for the gas pressure
 * with the Koch–Hill permeability k = ε²/β of the grains present, so the
 * gas can cross between columns and channel through the more permeable
 * medium (docs/theory/two_phase.md, docs/theory/dem_fingering.md).
 *
 * The container-frame picture: the floor moves with the container, and the
 * gas enters through it at U relative to the floor, so in the container's
 * frame the vibration is the body force ρ A ω² sin ωt on the grains and
 * leaves the gas flux through the floor at U.
 */

#include <granular/fluidization/koch_hill.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace granular::fluidization
{
  enum class GasFlow
  {
    columns,
    darcy
  };

  std::string to_string(GasFlow flow);

  struct GasParameters
  {
    double        superficial_velocity = 1.13; ///< U [m/s]
    double        velocity_over_umf    = 0.0;  ///< > 0: U = this × U_mf of the heavy medium
    GasProperties gas;
    GasFlow       flow                = GasFlow::columns;
    double        vibration_amplitude = 0.0;  ///< A [m]; 0: no vibration
    double        vibration_frequency = 10.0; ///< f [Hz]

    /// Declares the entries in subsection "Fluidization" (entered and left here).
    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads them back; throws InputError naming the entry for inconsistent values.
    void parse_parameters(dealii::ParameterHandler &prm);

    /**
     * U for a bed whose heavy medium has grains of diameter d, density ρ_p
     * and solid fraction φ: Superficial velocity, or Superficial velocity
     * over U_mf × U_mf when that is > 0, U_mf the flux at which drag and
     * pressure gradient carry the heavy grains' weight (gas_support_fraction
     * = 1, i.e. minimum_fluidization_velocity at gravity g (1 − φ)).
     */
    double resolved_superficial_velocity(double heavy_diameter, double heavy_particle_density,
                                         double heavy_solid_fraction, double gravity) const;

    /// Γ = A ω² / g.
    double vibration_acceleration_ratio(double gravity) const;
  };
} // namespace granular::fluidization

#endif
