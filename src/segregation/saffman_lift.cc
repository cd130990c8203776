#include "checks.h"

#include <granular/segregation/buoyancy.h>
#include <granular/segregation/saffman_lift.h>

#include <cmath>

namespace granular::segregation
{
  using namespace detail;

  double inertial_number(const Bed &bed, double shear_rate, double pressure)
  {
    constexpr const char *where = "inertial_number";
    bed.validate(where);
    require_finite(where, "shear rate", shear_rate, "1/s");
    require_positive(where, "pressure", pressure, "Pa");
    return std::abs(shear_rate) * bed.particle_diameter / std::sqrt(pressure / bed.particle_density);
  }

  double saffman_lift(const Bed &bed, const Intruder &intruder, const ShearState &flow,
                      const SaffmanFit &fit)
  {
    constexpr const char *where = "saffman_lift";
    bed.validate(where);
    intruder.validate(where);
    require_non_negative(where, "inertial number I", flow.inertial_number, "");
    require_non_negative(where, "friction coefficient mu", flow.friction, "");
    require_finite(where, "shear rate", flow.shear_rate, "1/s");
    require_finite(where, "Saffman fit a0", fit.a0, "");
    require_finite(where, "Saffman fit b0", fit.b0, "N/m");
    const double d_I  = intruder.diameter;
    const double d_p  = bed.particle_diameter;
    const double sign = (flow.shear_rate > 0.0) - (flow.shear_rate < 0.0);
    return -fit.a0 * fit.b0 * flow.inertial_number * std::sqrt(flow.friction) * (d_p / d_I - 1.0) *
           d_I * d_I / d_p * sign;
  }

  double van_der_vaart_lift(const Bed &bed, const Intruder &intruder, const ShearState &flow,
                            double intruder_solid_fraction, const SaffmanFit &fit)
  {
    return saffman_lift(bed, intruder, flow, fit) +
           generalised_archimedean_buoyancy(bed, intruder, intruder_solid_fraction);
  }
} // namespace granular::segregation
