#ifndef granular_tests_dem_setup_h
#define granular_tests_dem_setup_h

// Small builders shared by the DEM tests (header only, not a test file).

#include <granular/dem/system.h>

namespace granular::dem::testing
{
  /// A closed (non-periodic) cube of side L centred at the origin, no gravity.
  inline Domain open_box(double L)
  {
    Domain d;
    d.lo = Vector3::Constant(-0.5 * L);
    d.hi = Vector3::Constant(0.5 * L);
    return d;
  }

  inline DemSystemOptions quiet_settings(double fraction)
  {
    DemSystemOptions s;
    s.gravity            = Vector3::Zero();
    s.time_step_fraction = fraction;
    return s;
  }

  /// LSD of thesis Eq. 2.3–2.4: Hooke spring with restitution damping, no friction.
  inline ContactModelKeywords lsd()
  {
    return {"hooke", "restitution", "none", "coulomb"};
  }
  /// Hertz (Eq. 2.6) with LIGGGHTS' damping, frictionless.
  inline ContactModelKeywords hertz()
  {
    return {"hertz/material", "hertz/liggghts", "none", "coulomb"};
  }
} // namespace granular::dem::testing

#endif
