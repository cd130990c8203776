#ifndef granular_dem_wall_h
#define granular_dem_wall_h

/**
 * @file
 * Infinite plane walls, fixed, moving at constant velocity, or vibrated
 * x(t) = x0 + A sin(2π f t) d. A particle touches the plane from the side the
 * normal points to; the contact uses the particle law with the wall as a
 * partner of infinite radius and mass (contact_geometry.h). A rough base of
 * glued particles is a later addition: fixed particles (infinite mass) would
 * enter as ordinary pair partners. A motion of the whole container (all walls
 * together) is a WallMotion of the system (wall_motion.h), added to this.
 */

#include <granular/dem/contact_geometry.h>
#include <granular/dem/wall_motion.h>

namespace granular::dem
{
  struct PlaneWall
  {
    enum class Motion { fixed, constant_velocity, vibrated };

    Vector3 point  = Vector3::Zero();  ///< [m] a point of the plane at t = 0
    Vector3 normal = Vector3::UnitZ(); ///< unit normal pointing into the domain
    int     species = 0;               ///< material the wall is made of
    Motion  motion  = Motion::fixed;
    Vector3 velocity  = Vector3::Zero(); ///< [m/s] for constant_velocity
    Vector3 direction = Vector3::UnitZ(); ///< unit direction of vibration
    double  amplitude = 0.0;             ///< [m] A
    double  frequency = 0.0;             ///< [Hz] f

    Vector3 displacement(double t) const
    {
      switch (motion)
        {
          case Motion::constant_velocity:
            return velocity * t;
          case Motion::vibrated:
            return sinusoidal_displacement(amplitude, frequency, direction, t);
          default:
            return Vector3::Zero();
        }
    }

    Vector3 wall_velocity(double t) const
    {
      switch (motion)
        {
          case Motion::constant_velocity:
            return velocity;
          case Motion::vibrated:
            return sinusoidal_velocity(amplitude, frequency, direction, t);
          default:
            return Vector3::Zero();
        }
    }

    /// Signed distance of x from the plane at time t (positive on the domain side).
    double distance(const Vector3 &x, double t) const
    {
      return (x - point - displacement(t)).dot(normal);
    }
  };
} // namespace granular::dem

#endif
