#ifndef granular_dem_servo_h
#define granular_dem_servo_h

/**
 * @file
 * A damped load servo for a rigid wall of glued particles (DemSystem glued
 * groups) along one axis: the wall is given a virtual mass M and obeys
 *
 *     M dv/dt = F_contact − F_target − c v,      c = 2 ζ sqrt(K M),
 *
 * where F_contact is the contact force the particles exert on the wall
 * along the axis (positive pushing it outwards), F_target the imposed load
 * (P A for a pressure P on an area A), K an estimate of the stiffness of
 * the packing behind the wall and ζ a damping ratio. In a steady state the
 * mean wall velocity is zero, so the mean contact force equals the target
 * exactly, whatever c; the damping only suppresses the wall–packing
 * oscillation. Semi-implicit Euler in the damping term (unconditionally
 * stable in c), explicit in the force, once per DEM step.
 */

namespace granular::dem
{
  struct ServoOptions
  {
    double target_force = 0.0; ///< [N] F_target (> 0 pushes the wall inwards)
    double mass         = 0.0; ///< [kg] M, > 0
    double damping      = 0.0; ///< [kg/s] c >= 0
  };

  /// c = 2 ζ sqrt(K M) for a stiffness estimate K [N/m] and damping ratio ζ.
  double servo_damping(double stiffness, double mass, double damping_ratio);

  class LoadServo
  {
  public:
    /// InputError unless mass > 0, damping >= 0 and target finite.
    explicit LoadServo(const ServoOptions &settings);
    /// Advances the wall velocity by dt [s] given the measured contact
    /// force [N]; returns the new velocity [m/s] (outwards positive).
    double update(double contact_force, double dt);
    double velocity() const { return v; }

  private:
    ServoOptions s;
    double        v = 0.0;
  };
} // namespace granular::dem

#endif
