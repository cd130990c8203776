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
 *     set Model = none | prescribed | drag
 *     set Gravity = 9.81                   # [m/s^2] the full gravity
 *     # prescribed:
 *     set Effective gravity      = 0       # [m/s^2] > 0: s_i = 1 − g_eff/g for both
 *     set Gas pressure gradient  = 0       # [Pa/m] > 0: s_i = G/(φ_i ρ_i g), one gradient for both
 *     set Heavy support fraction = 0       # else each medium's own s
 *     set Light support fraction = 0
 *     # drag (Koch–Hill, koch_hill.h, grains at rest):
 *     set Superficial gas velocity = 1.13  # [m/s]
 *     set Gas viscosity = 1.8e-5           # [Pa s]
 *     set Gas density   = 1.2              # [kg/m^3]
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

  /// What the drag model needs of a medium's grains.
  struct Grains
  {
    double diameter         = 1e-3;   ///< d [m]
    double particle_density = 2500.0; ///< ρ_p [kg/m^3]
    double solid_fraction   = 0.6;    ///< φ [-]
  };

  struct SupportFractions
  {
    double heavy = 0, light = 0;
  };

  struct FluidizationModel
  {
    Model         model             = Model::none;
    double        gravity           = 9.81; ///< [m/s^2]
    double        effective_gravity = 0.0;  ///< [m/s^2], prescribed; 0: use the fractions
    double        pressure_gradient = 0.0;  ///< [Pa/m], prescribed; 0: use the fractions
    double        heavy_support     = 0.0;
    double        light_support     = 0.0;
    double        superficial_velocity = 1.13; ///< [m/s], drag
    GasProperties gas;

    /// Declares subsection "Fluidization" at the current level.
    static void declare_parameters(dealii::ParameterHandler &prm);
    /// Reads it back; throws InputError naming the entry for bad values.
    void parse_parameters(dealii::ParameterHandler &prm);

    /// s_H, s_L for the two media.
    SupportFractions support_fractions(const Grains &heavy, const Grains &light) const;
    /// One line for logs and summary.json, e.g. "drag: U = 1.13 m/s".
    std::string describe() const;
  };
} // namespace granular::fluidization

#endif
