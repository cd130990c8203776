#include "checks.h"

#include <granular/segregation/buoyancy.h>

#include <cmath>

namespace granular::segregation
{
  using namespace detail;

  double intruder_solid_fraction(const Bed &bed, const Intruder &intruder, const SolidFractionFit &fit)
  {
    constexpr const char *where = "intruder_solid_fraction";
    bed.validate(where);
    intruder.validate(where);
    if (!(fit.exponent < 0.0) || !std::isfinite(fit.exponent))
      analysis::reject_argument(where, "solid-fraction fit exponent c", fit.exponent, "(-inf, 0)");
    // The fit was made for intruders at least as large as the bed particles;
    // below that (d_I/d_p)^c > 1 and φ_I would fall under φ, even below 0.
    const double D = intruder.size_ratio(bed);
    if (!(D >= 1.0))
      analysis::reject_argument(where, "size ratio d_I/d_p", D, "[1, inf)");
    return (bed.solid_fraction - 1.0) * std::pow(D, fit.exponent) + 1.0;
  }

  double intruder_solid_fraction(const Intruder &intruder, double voronoi_volume)
  {
    constexpr const char *where = "intruder_solid_fraction";
    intruder.validate(where);
    require_positive(where, "Voronoi volume", voronoi_volume, "m^3");
    const double phi_I = intruder.volume() / voronoi_volume;
    if (!(phi_I <= 1.0))
      analysis::reject_argument(where, "Voronoi volume / intruder volume", 1.0 / phi_I, "[1, inf)");
    return phi_I;
  }

  double classic_archimedean_buoyancy(const Bed &bed, const Intruder &intruder)
  {
    constexpr const char *where = "classic_archimedean_buoyancy";
    bed.validate(where);
    intruder.validate(where);
    return bed.bulk_density() * bed.gravity * intruder.volume();
  }

  double generalised_archimedean_buoyancy(const Bed &bed, const Intruder &intruder,
                                          double intruder_solid_fraction)
  {
    constexpr const char *where = "generalised_archimedean_buoyancy";
    bed.validate(where);
    intruder.validate(where);
    require_fraction(where, "intruder solid fraction", intruder_solid_fraction);
    return bed.bulk_density() / intruder_solid_fraction * bed.gravity * intruder.volume();
  }

  double hydrostatic_buoyancy(double pressure_gradient, double volume)
  {
    constexpr const char *where = "hydrostatic_buoyancy";
    require_finite(where, "pressure gradient dP/dy", pressure_gradient, "Pa/m");
    require_positive(where, "volume", volume, "m^3");
    return -pressure_gradient * volume;
  }
} // namespace granular::segregation
