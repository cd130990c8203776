#include "checks.h"

#include <granular/segregation/guillard_lift.h>

#include <cmath>

namespace granular::segregation
{
  using namespace detail;

  double guillard_lift(double intruder_diameter, const GuillardCoefficients &coefficients,
                       double pressure_gradient, double shear_stress_gradient)
  {
    constexpr const char *where = "guillard_lift";
    require_positive(where, "intruder diameter", intruder_diameter, "m");
    require_finite(where, "pressure factor F", coefficients.pressure_factor, "");
    require_finite(where, "shear-stress factor G", coefficients.shear_stress_factor, "");
    require_finite(where, "pressure gradient dP/dy", pressure_gradient, "Pa/m");
    require_finite(where, "shear-stress gradient d|tau|/dy", shear_stress_gradient, "Pa/m");
    const double area = M_PI * intruder_diameter * intruder_diameter / 4.0;
    return -area * (coefficients.pressure_factor * pressure_gradient +
                    coefficients.shear_stress_factor * shear_stress_gradient);
  }
} // namespace granular::segregation
