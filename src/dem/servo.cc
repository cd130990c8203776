#include <granular/dem/servo.h>
#include <granular/core/errors.h>

#include <cmath>
#include <string>

namespace granular::dem
{
  double servo_damping(double stiffness, double mass, double damping_ratio)
  {
    if (!(stiffness > 0.0) || !(mass > 0.0) || !(damping_ratio >= 0.0))
      throw InputError("DEM servo: need stiffness > 0, mass > 0 and damping ratio >= 0");
    return 2.0 * damping_ratio * std::sqrt(stiffness * mass);
  }

  LoadServo::LoadServo(const ServoOptions &settings)
    : s(settings)
  {
    if (!(s.mass > 0.0) || !(s.damping >= 0.0) || !std::isfinite(s.damping) ||
        !std::isfinite(s.target_force))
      throw InputError("DEM servo: need mass > 0 kg, damping >= 0 kg/s and a finite target "
                       "force, got M = " + std::to_string(s.mass) + ", c = " +
                       std::to_string(s.damping) + ", F = " + std::to_string(s.target_force));
  }

  double LoadServo::update(double contact_force, double dt)
  {
    if (!std::isfinite(contact_force))
      throw NumericalFailure("DEM servo: non-finite wall force " + std::to_string(contact_force) +
                             " N");
    // (v' - v) M / dt = F - F_target - c v'  (implicit in the damping term)
    v = (s.mass * v + dt * (contact_force - s.target_force)) / (s.mass + dt * s.damping);
    return v;
  }
} // namespace granular::dem
