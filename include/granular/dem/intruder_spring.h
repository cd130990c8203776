#ifndef granular_dem_intruder_spring_h
#define granular_dem_intruder_spring_h

/**
 * @file
 * One intruder held on a virtual spring (Guillard et al. 2016; thesis
 * Fig. 4.1, 5.1): a moving particle of the bed, grown (or shrunk) into the
 * intruder, pulled towards an anchor x_0 by F_s = −k (x − x_0), along the
 * vertical only or along every axis. The mean extension of the spring
 * gives the lift F_lift = −(F_s + F_g) = k ⟨z − z_0⟩ + m_I g (Eq. 4.8).
 */

#include <granular/dem/system.h>

#include <cstddef>
#include <functional>

namespace granular::dem
{
  struct IntruderSpring
  {
    std::size_t particle  = 0;
    Vector3     anchor    = Vector3::Zero(); ///< [m] x_0
    double      stiffness = 80.0;            ///< [N/m] k, > 0
    int         up        = 2;               ///< the vertical axis
    bool        all_axes  = false;           ///< false: along `up` only, free across it

    /// F_s [N] on the intruder at x.
    Vector3 force(const Vector3 &x) const;
    /// z − z_0 [m] of the intruder now.
    double  extension(const ParticleSet &particles) const;
  };

  /// The moving particle nearest `target` (minimum image), as the
  /// intruder's seed; InputError if the system has none. `distance` [m]
  /// receives how far it is.
  std::size_t nearest_moving_particle(const DemSystem &system, const Vector3 &target, double *distance = nullptr);

  /// The spring as the system's external force (replacing any other).
  void attach_spring(DemSystem &system, const IntruderSpring &spring);

  /**
   * Grows (or shrinks) particle i into `species` with `radius`: in
   * `stages` equal steps of radius with `run_stage` called after each
   * (it runs the system; a scene samples there), or at once when
   * stages ≤ 1 or the particle shrinks.
   */
  void grow_particle(DemSystem &system, std::size_t i, int species, double radius, unsigned stages,
                     const std::function<void()> &run_stage);
} // namespace granular::dem

#endif
