#include "checks.h"

#include <granular/segregation/bed.h>

#include <cmath>

namespace granular::segregation
{
  using namespace detail;

  void Bed::validate(const char *function) const
  {
    require_fraction(function, "bed solid fraction", solid_fraction);
    require_positive(function, "bed particle density", particle_density, "kg/m^3");
    require_positive(function, "bed particle diameter", particle_diameter, "m");
    require_positive(function, "gravity", gravity, "m/s^2");
  }

  double Intruder::volume() const { return M_PI * diameter * diameter * diameter / 6.0; }

  double Intruder::weight(const Bed &bed) const { return density * volume() * bed.gravity; }

  void Intruder::validate(const char *function) const
  {
    require_positive(function, "intruder diameter", diameter, "m");
    require_positive(function, "intruder density", density, "kg/m^3");
  }
} // namespace granular::segregation
