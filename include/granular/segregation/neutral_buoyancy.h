#ifndef granular_segregation_neutral_buoyancy_h
#define granular_segregation_neutral_buoyancy_h

/**
 * @file
 * The neutral-buoyancy limit of chapter 5's lift model (thesis Eq. 5.33,
 * Fig. 5.13): the intruder density at which the lift equals the weight,
 *   (2 − e^{−ΔT/T_0 + ΔP/P_0}) ρ_p/ρ_I = 1
 *   ⇔ ρ_I/ρ_p = 2 − e^{−ΔT/T_0 + ΔP/P_0}.
 * The lift does not depend on ρ_I, so the limit is explicit once the
 * disturbance is known; the disturbance depends on d_I/d_p and comes from
 * coarse-grained DEM runs (the thesis gives Fig. 5.9's points, no formula),
 * so the curve takes it as a function of d_I/d_p supplied by the caller.
 * Where e^{…} ≥ 2 the lift is not upward and no intruder density floats.
 */

#include <granular/segregation/thermal_lift.h>

#include <functional>
#include <optional>
#include <vector>

namespace granular::segregation
{
  /// ρ_I/ρ_p [-] at which lift and weight balance, or nothing if no
  /// positive density does.
  std::optional<double> neutral_density_ratio(const ThermalPerturbation &perturbation);

  /// (lift − weight)/(ρ_p g V_I) [-] for density ratio ρ_I/ρ_p > 0: zero
  /// on the neutral curve, positive where the intruder rises.
  double net_thermal_lift(const ThermalPerturbation &perturbation, double density_ratio);

  struct NeutralBuoyancyPoint
  {
    double                size_ratio = 0.0; ///< d_I/d_p [-]
    std::optional<double> density_ratio;    ///< ρ_I/ρ_p [-] on the curve, if any
  };

  /// The curve at each d_I/d_p > 0 of `size_ratios`, with the disturbance
  /// (ΔP/P_0, ΔT/T_0) at that size from `perturbation_at`.
  std::vector<NeutralBuoyancyPoint>
  neutral_buoyancy_curve(const std::vector<double> &size_ratios,
                         const std::function<ThermalPerturbation(double)> &perturbation_at);
} // namespace granular::segregation

#endif
