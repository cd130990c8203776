#include "checks.h"

#include <granular/core/errors.h>
#include <granular/segregation/neutral_buoyancy.h>

#include <string>

namespace granular::segregation
{
  using namespace detail;

  std::optional<double> neutral_density_ratio(const ThermalPerturbation &perturbation)
  {
    // The lift per ρ_p g V_I does not depend on ρ_I, so the weight it holds
    // up is the neutral density itself.
    const double ratio = 2.0 - density_change(perturbation);
    if (!(ratio > 0.0))
      return std::nullopt;
    return ratio;
  }

  double net_thermal_lift(const ThermalPerturbation &perturbation, double density_ratio)
  {
    require_positive("net_thermal_lift", "density ratio rho_I/rho_p", density_ratio, "");
    return (2.0 - density_change(perturbation)) - density_ratio;
  }

  std::vector<NeutralBuoyancyPoint>
  neutral_buoyancy_curve(const std::vector<double> &size_ratios,
                         const std::function<ThermalPerturbation(double)> &perturbation_at)
  {
    constexpr const char *where = "neutral_buoyancy_curve";
    // An empty callable is the caller's bug, not the user's input.
    if (!perturbation_at)
      throw InternalError(std::string(where) + ": no disturbance function of d_I/d_p given");
    std::vector<NeutralBuoyancyPoint> curve;
    curve.reserve(size_ratios.size());
    for (const double D : size_ratios)
      {
        require_positive(where, "size ratio d_I/d_p", D, "");
        curve.push_back({D, neutral_density_ratio(perturbation_at(D))});
      }
    return curve;
  }
} // namespace granular::segregation
