#include "checks.h"

#include <granular/segregation/jing_buoyancy.h>

#include <cmath>

namespace granular::segregation
{
  using namespace detail;

  double jing_size_factor(double size_ratio, const JingFit &fit)
  {
    constexpr const char *where = "jing_size_factor";
    require_positive(where, "size ratio d_I/d_p", size_ratio, "");
    require_finite(where, "Jing fit c1", fit.c1, "");
    require_finite(where, "Jing fit c2", fit.c2, "");
    require_positive(where, "Jing fit a1", fit.a1, "");
    require_positive(where, "Jing fit a2", fit.a2, "");
    return (1.0 - fit.c1 * std::exp(-size_ratio / fit.a1)) * (1.0 + fit.c2 * std::exp(-size_ratio / fit.a2));
  }

  double jing_lift(const Bed &bed, const Intruder &intruder, const JingFit &fit)
  {
    constexpr const char *where = "jing_lift";
    bed.validate(where);
    intruder.validate(where);
    return jing_size_factor(intruder.size_ratio(bed), fit) * bed.bulk_density() * bed.gravity *
           intruder.volume();
  }
} // namespace granular::segregation
