#include "checks.h"

#include <granular/segregation/buoyancy.h>
#include <granular/segregation/slow_drag.h>

#include <cmath>

namespace granular::segregation
{
  using namespace detail;

  double albert_drag_coefficient(double packing_constant, double restitution)
  {
    constexpr const char *where = "albert_drag_coefficient";
    require_positive(where, "packing constant B", packing_constant, "");
    require_fraction(where, "restitution coefficient e", restitution);
    return packing_constant * std::sqrt(32.0 * M_PI * M_PI / (27.0 * restitution * restitution));
  }

  double slow_regime_drag(const Bed &bed, const Intruder &intruder, double coefficient,
                          double bed_height, double height)
  {
    constexpr const char *where = "slow_regime_drag";
    bed.validate(where);
    intruder.validate(where);
    require_non_negative(where, "drag coefficient beta", coefficient, "");
    require_finite(where, "bed height y_b", bed_height, "m");
    require_finite(where, "intruder height y", height, "m");
    // Above the surface there is no column of grains to drag on.
    if (!(height <= bed_height))
      analysis::reject_argument(where, "intruder depth y_b - y", bed_height - height, "[0, inf) m");
    const double d = intruder.diameter;
    return coefficient * bed.particle_density * bed.gravity * (bed_height - height) * d * d;
  }

  double convective_lift(const Bed &bed, const Intruder &intruder, double intruder_solid_fraction,
                         double coefficient, double bed_height, double height)
  {
    return generalised_archimedean_buoyancy(bed, intruder, intruder_solid_fraction) +
           slow_regime_drag(bed, intruder, coefficient, bed_height, height);
  }
} // namespace granular::segregation
