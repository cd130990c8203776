#ifndef granular_fluidization_fluidization_model_h
#define granular_fluidization_fluidization_model_h

/**
 * @file
 * How much of each medium's weight the fluidising gas carries: the support
 * fraction s_i ≥ 0 of medium i (s_i > 1: the gas pushes the medium up). A continuum medium then feels the net
 * weight (1 − s_i) φ_i ρ_i g, and because the gas pressure never enters the
 * solids' momentum balance, the solution pressure is the contact pressure
 * that sets the yield stress μ_s P. Both the driving buoyancy and the
 * yield stress follow from the one choice (docs/theory/two_phase.md):
 *
 *   subsection Fluidization
 *     # the gas and the vibration (gas_parameters.h, shared with dem_fingering):
 *     set Superficial velocity, Gas density, Gas viscosity, Gas flow, Vibration ...
 *     # what the continuum makes of them:
 *     set Model = none | prescribed | drag
 *     set Gravity = 9.81                   # [m/s^2] the full gravity
 *     # prescribed:
 *     set Effective gravity      = 0       # [m/s^2] > 0: s_i = 1 − g_eff/g for both
 *     set Gas pressure gradient  = 0       # [Pa/m] > 0: s_i = G/(φ_i ρ_i g), one gradient for both
 *     set Heavy support fraction = 0       # else each medium's own s
 *     set Light support fraction = 0
 *     # drag: Koch–Hill (koch_hill.h) on grains at rest at the Superficial velocity
 *     # the gas' resistance to the grains' motion (drag_friction below):
 *     set Drag on grain motion = none | prescribed | koch-hill
 *     set Heavy drag coefficient = 0       # [kg/(m^3 s)] prescribed
 *     set Light drag coefficient = 0
 *     # the container's vibration (Vibration amplitude, frequency) resolved by
 *     set Vibration steps per period = 20  # the time step
 *   end
 *
 * The stability module's (η, g_eff) calibration is a `prescribed` model
 * with Effective gravity = its g_eff: the gas carries the same share of
 * each medium's weight, so the density contrast is reduced as much as the
 * contact pressure. A Gas pressure gradient G carries the same force per
 * volume in both media instead: the contrast φ(ρ_H − ρ_L) g stays whole
 * while the contact pressure falls (docs/theory/two_phase.md says which
 * the thesis' numbers point to).
 */

#include <granular/fluidization/gas_parameters.h>
#include <granular/fluidization/koch_hill.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace granular::fluidization
{
  enum class Model
  {
    none,
    prescribed,
    drag
  };

  std::string to_string(Model model);

  /// The gas' resistance to the grains' motion through it.
  enum class MotionDrag
  {
    none,       ///< the support only (the grains move through the gas freely)
    prescribed, ///< an isotropic β per medium
    koch_hill   ///< Koch–Hill linearised about the base state, gas straight up
  };

  std::string to_string(MotionDrag drag);

  /**
   * A linear friction per bulk volume on a medium's velocity u: −β u,
   * apart across and along gravity [kg/(m^3 s)].
   *
   * koch-hill: the grains at rest see the interstitial slip w0 = U/ε
   * (ε = 1 − φ). Moving with u, each grain's slip changes; with the gas
   * going straight up each column, as the DEM's `Gas flow = columns`
   * (u_f = (U − φ u_z)/ε, no lateral gas flow), a region moving together
   * changes its slip by −u_z/ε along and −u_x across. The drag per bulk
   * volume φ (a + b|w|) w (koch_hill.h) then changes by
   *
   *   across:  −φ (a + b w0) u_x,    along:  −φ (a + 2 b w0) u_z / ε.
   *
   * The gas pressure gradient that goes with it is the same for the grains
   * (−φ ∇p_g, a gradient where φ is uniform): it shifts the pressure, not the
   * motion, and is left out of the contact pressure's perturbation. (With a
   * gas that can redistribute through the bed, as the DEM's `darcy`, a
   * solenoidal motion at constant φ carries the gas along and feels no such
   * drag; docs/theory/two_phase.md.)
   */
  struct DragFriction
  {
    double lateral = 0, vertical = 0;
  };

  /// What the drag model needs of a medium's grains.
  struct Grains
  {
    double diameter         = 1e-3;   ///< d [m]
    double particle_density = 2500.0; ///< ρ_p [kg/m^3]
    double solid_fraction   = 0.6;    ///< φ [-]
  };

  /// [Pa] φ ρ_p (A ω)²/2: the kinetic pressure of grains `g` agitated at the
  /// velocity amplitude A ω of a floor vibrated at amplitude A [m] and
  /// frequency f [Hz] (ω = 2π f), their mean-square velocity (A ω)²/2 in the
  /// vibrated direction. The continuum's agitation closure; the DEM scenes
  /// report it beside their measured kinetic pressure.
  double vibration_agitation_pressure(const Grains &g, double amplitude, double frequency);

  struct SupportFractions
  {
    double heavy = 0, light = 0;
  };

  /// The continuum's use of the bed's gas (GasParameters: U, the gas, the
  /// gas flow and the vibration, read from the same subsection).
  struct FluidizationModel : GasParameters
  {
    Model         model             = Model::none;
    double        gravity           = 9.81; ///< [m/s^2]
    double        effective_gravity = 0.0;  ///< [m/s^2], prescribed; 0: use the fractions
    double        pressure_gradient = 0.0;  ///< [Pa/m], prescribed; 0: use the fractions
    double        heavy_support     = 0.0;
    double        light_support     = 0.0;
    MotionDrag    motion_drag = MotionDrag::none;
    double        heavy_drag = 0.0, light_drag = 0.0; ///< [kg/(m^3 s)], prescribed motion drag
    unsigned int  vibration_steps_per_period = 20;
    bool          agitation_floor = true; ///< Agitation pressure = vibration
    /// [s] the longest time step that resolves the vibration (1/(f N));
    /// infinity without vibration.
    double        vibration_time_step() const;

    /// Declares subsection "Fluidization" at the current level (GasParameters' entries too).
    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads it back; throws InputError naming the entry for bad values.
    /// Superficial velocity over U_mf needs the heavy grains: call
    /// resolve_superficial_velocity() once they are known.
    void parse_parameters(dealii::ParameterHandler &prm);
    /// Sets superficial_velocity from Superficial velocity over U_mf (if > 0)
    /// and checks what needs it (koch-hill drag on grain motion).
    void resolve_superficial_velocity(const Grains &heavy);

    /// s_H, s_L for the two media.
    SupportFractions support_fractions(const Grains &heavy, const Grains &light) const;
    /// β of one medium (`heavy` picks the prescribed coefficient).
    DragFriction drag_friction(const Grains &grains, bool heavy) const;
    /// One line for logs and summary.json, e.g. "drag: U = 1.13 m/s".
    /// [Pa] φ ρ_p (A ω)²/2 of `heavy` with Agitation pressure = vibration
    /// and a vibrating container, else 0: the floor of the laws' pressure.
    double agitation_pressure(const Grains &heavy) const;
    std::string describe() const;
  };
} // namespace granular::fluidization

#endif
