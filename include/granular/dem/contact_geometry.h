#ifndef granular_dem_contact_geometry_h
#define granular_dem_contact_geometry_h

/**
 * @file
 * The kinematics of one contact, the only input of the contact law besides
 * the coefficients. A wall is a partner of infinite radius and infinite mass:
 * pair and wall contacts build the same ContactGeometry through one function,
 * so there is one force law for both.
 */

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products
#include <limits>

namespace granular::dem
{
  using Vector3 = Eigen::Vector3d;

  struct ContactGeometry
  {
    Vector3 normal;      ///< unit vector from partner j to particle i
    double  overlap = 0; ///< [m] δ = r_i + r_j - distance (> 0 in contact)
    double  r_eff   = 0; ///< [m] R* = 1/(1/r_i + 1/r_j)
    double  m_eff   = 0; ///< [kg] m* = 1/(1/m_i + 1/m_j)
    Vector3 v_rel;       ///< [m/s] velocity of i's contact point relative to j's
  };

  /// One side of a contact. A wall has radius = mass = infinity and no spin.
  struct ContactPartner
  {
    double  radius;
    double  mass;
    Vector3 velocity;
    Vector3 angular_velocity;
  };

  constexpr double infinite = std::numeric_limits<double>::infinity();

  /**
   * Geometry of a contact with unit normal `n` (from j to i) and overlap δ.
   * The contact points sit at x_i - r_i n and x_j + r_j n; for a wall the
   * lever r_j ω_j is zero by definition, never ∞·0.
   */
  inline ContactGeometry make_geometry(const Vector3 &n, double overlap,
                                       const ContactPartner &i, const ContactPartner &j)
  {
    ContactGeometry g;
    g.normal  = n;
    g.overlap = overlap;
    g.r_eff   = 1.0 / (1.0 / i.radius + 1.0 / j.radius);
    g.m_eff   = 1.0 / (1.0 / i.mass + 1.0 / j.mass);
    Vector3 lever_spin = i.radius * i.angular_velocity;
    if (j.radius != infinite)
      lever_spin += j.radius * j.angular_velocity;
    g.v_rel = i.velocity - j.velocity - lever_spin.cross(n);
    return g;
  }
} // namespace granular::dem

#endif
