#ifndef granular_dem_wall_motion_h
#define granular_dem_wall_motion_h

/**
 * @file
 * A prescribed motion of the whole container: every plane wall of a
 * DemSystem is displaced by offset(t) and moves with velocity(t), on top of
 * its own PlaneWall motion (DemSystem::set_wall_motion). The default, `none`,
 * is the static container: nothing is added and the arithmetic of the wall
 * contacts is that of a system without it, bit for bit.
 *
 * `sinusoidal` is the vibrated bed of the fingering experiments,
 * offset(t) = A sin(ω t) e, ω = 2π f, so velocity = A ω cos(ω t) e and
 * acceleration = −A ω² sin(ω t) e. Its dimensionless peak acceleration is
 * Γ = A ω² / g: a particle resting on a floor vibrated along the vertical
 * leaves it when the floor's acceleration first reaches −g, i.e. at
 * sin(ω t) = 1/Γ, which happens only for Γ > 1.
 */

#include <granular/dem/contact_geometry.h>

#include <cmath>

namespace granular::dem
{
  /// A A sin(2π f t) e: the displacement of a sinusoidal vibration (shared by
  /// PlaneWall's `vibrated` motion and WallMotion).
  inline Vector3 sinusoidal_displacement(double amplitude, double frequency, const Vector3 &e,
                                         double t)
  {
    return amplitude * std::sin(2.0 * M_PI * frequency * t) * e;
  }

  /// Its time derivative A 2π f cos(2π f t) e.
  inline Vector3 sinusoidal_velocity(double amplitude, double frequency, const Vector3 &e, double t)
  {
    return amplitude * 2.0 * M_PI * frequency * std::cos(2.0 * M_PI * frequency * t) * e;
  }

  struct WallMotion
  {
    enum class Kind { none, sinusoidal };

    Kind    kind      = Kind::none;
    Vector3 direction = Vector3::UnitZ(); ///< unit direction of the vibration
    double  amplitude = 0.0;              ///< [m] A
    double  frequency = 0.0;              ///< [Hz] f

    /// z(t) = A sin(2π f t) along `direction` (unit length is enforced by
    /// DemSystem::set_wall_motion).
    static WallMotion sinusoidal(double amplitude, double frequency,
                                 const Vector3 &direction = Vector3::UnitZ())
    {
      return {Kind::sinusoidal, direction, amplitude, frequency};
    }

    /// The vibration of peak acceleration Γ g at frequency f: A = Γ g / ω².
    static WallMotion with_peak_acceleration(double gamma, double g, double frequency,
                                             const Vector3 &direction = Vector3::UnitZ())
    {
      const double omega = 2.0 * M_PI * frequency;
      return sinusoidal(gamma * g / (omega * omega), frequency, direction);
    }

    bool moving() const { return kind != Kind::none; }

    /// [m] displacement of every wall from its own position at time t.
    Vector3 offset(double t) const
    {
      return moving() ? sinusoidal_displacement(amplitude, frequency, direction, t)
                      : Vector3::Zero();
    }
    /// [m/s] velocity added to every wall's own velocity.
    Vector3 velocity(double t) const
    {
      return moving() ? sinusoidal_velocity(amplitude, frequency, direction, t) : Vector3::Zero();
    }
    /// [m/s²] −A ω² sin(ω t) e.
    Vector3 acceleration(double t) const
    {
      const double omega = 2.0 * M_PI * frequency;
      return moving() ? Vector3(-omega * omega * offset(t)) : Vector3::Zero();
    }
    /// [m/s²] A ω², i.e. Γ g.
    double peak_acceleration() const
    {
      const double omega = 2.0 * M_PI * frequency;
      return moving() ? amplitude * omega * omega : 0.0;
    }
  };
} // namespace granular::dem

#endif
