#include "checks.h"

#include <granular/segregation/thermal_lift.h>

#include <cmath>

namespace granular::segregation
{
  using namespace detail;

  ThermalPerturbation thermal_perturbation(const CoarseGrainedState &reference,
                                           const CoarseGrainedState &with_intruder)
  {
    constexpr const char *where = "thermal_perturbation";
    require_positive(where, "reference pressure P_0", reference.pressure, "Pa");
    require_positive(where, "reference temperature T_0", reference.temperature, "J");
    require_non_negative(where, "pressure with the intruder P_1", with_intruder.pressure, "Pa");
    require_non_negative(where, "temperature with the intruder T_1", with_intruder.temperature, "J");
    return {(with_intruder.pressure - reference.pressure) / reference.pressure,
            (with_intruder.temperature - reference.temperature) / reference.temperature};
  }

  double density_change(const ThermalPerturbation &perturbation)
  {
    constexpr const char *where = "density_change";
    require_finite(where, "pressure change dP/P_0", perturbation.pressure_change, "");
    require_finite(where, "temperature change dT/T_0", perturbation.temperature_change, "");
    // Integrating dn/n = −α dT + k_p dP with α = 1/T_0, k_p = 1/P_0 (Eq. 5.14–5.18).
    return std::exp(-perturbation.temperature_change + perturbation.pressure_change);
  }

  double net_buoyancy_force(const ThermalPerturbation &perturbation, const Bed &bed,
                            const Intruder &intruder)
  {
    constexpr const char *where = "net_buoyancy_force";
    bed.validate(where);
    intruder.validate(where);
    return (1.0 - density_change(perturbation)) * bed.bulk_density() * bed.gravity * intruder.volume();
  }

  double thermal_lift(const ThermalPerturbation &perturbation, const Bed &bed, const Intruder &intruder)
  {
    constexpr const char *where = "thermal_lift";
    bed.validate(where);
    intruder.validate(where);
    // F_nb/a with a ≈ φ, plus the weight of an intruder as dense as the bed
    // particles (Eq. 5.29–5.31).
    return (2.0 - density_change(perturbation)) * bed.particle_density * bed.gravity * intruder.volume();
  }

  double normalised_thermal_lift(const ThermalPerturbation &perturbation, double density_ratio)
  {
    require_positive("normalised_thermal_lift", "density ratio rho_I/rho_p", density_ratio, "");
    return (2.0 - density_change(perturbation)) / density_ratio;
  }

  double normalised_thermal_lift(const CoarseGrainedState &reference,
                                 const CoarseGrainedState &with_intruder, double density_ratio)
  {
    return normalised_thermal_lift(thermal_perturbation(reference, with_intruder), density_ratio);
  }
} // namespace granular::segregation
