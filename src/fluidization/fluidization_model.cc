// The fluidization component: declares its entries, reads them back and
// turns the chosen model into the two media's gas support fractions.
#include <granular/core/errors.h>
#include <granular/fluidization/fluidization_model.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace granular::fluidization
{
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  std::string to_string(const Model model)
  {
    switch (model)
      {
        case Model::none:
          return "none";
        case Model::prescribed:
          return "prescribed";
        case Model::drag:
          return "drag";
      }
    return "?";
  }

  std::string to_string(const MotionDrag drag)
  {
    switch (drag)
      {
        case MotionDrag::none:
          return "none";
        case MotionDrag::prescribed:
          return "prescribed";
        case MotionDrag::koch_hill:
          return "koch-hill";
      }
    return "?";
  }

  void FluidizationModel::declare_parameters(ParameterHandler &prm)
  {
    GasParameters::declare_parameters(prm);
    prm.enter_subsection("Fluidization");
    prm.declare_entry("Model", "none", Patterns::Selection("none|prescribed|drag"),
                      "[-] How much of each medium's weight the gas carries: none (dry bed), prescribed "
                      "(Effective gravity, or a support fraction per medium), drag (Koch-Hill drag of the "
                      "Superficial velocity on grains at rest).");
    prm.declare_entry("Gravity", "9.81", Patterns::Double(1e-300, 1e300), "[m/s^2] Full gravity g (along -z).");
    prm.declare_entry("Effective gravity", "0", Patterns::Double(0, 1e300),
                      "[m/s^2] prescribed: > 0 sets both support fractions to 1 - g_eff/g (the stability "
                      "module's (eta, g_eff) calibration); 0: use the two support fractions.");
    prm.declare_entry("Gas pressure gradient", "0", Patterns::Double(0, 1e300),
                      "[Pa/m] prescribed: > 0 (and Effective gravity 0): the gas carries this force per volume in "
                      "both media, s_i = G/(phi_i rho_i g); the density contrast stays whole, the contact pressure "
                      "falls (a medium with s_i > 1 is pushed up and its contact pressure floored).");
    prm.declare_entry("Heavy support fraction", "0", Patterns::Double(0, 1),
                      "[-] prescribed: share of the heavy medium's weight the gas carries.");
    prm.declare_entry("Light support fraction", "0", Patterns::Double(0, 1),
                      "[-] prescribed: share of the light medium's weight the gas carries.");
    prm.declare_entry("Drag on grain motion", "none", Patterns::Selection("none|prescribed|koch-hill"),
                      "[-] The gas' resistance to the grains' motion through it, a linear friction -beta u per "
                      "bulk volume in the momentum balance (implicit, exact in Newton's Jacobian): none; "
                      "prescribed (Heavy and Light drag coefficient, the same in every direction); koch-hill "
                      "(the Koch-Hill drag at Superficial velocity linearised about grains at rest, with the "
                      "gas going straight up each column: phi (a + b w0) across gravity and phi (a + 2 b w0)/eps "
                      "along it, w0 = U/eps). Independent of Model, which sets the weight the gas carries.");
    prm.declare_entry("Heavy drag coefficient", "0", Patterns::Double(0, 1e12),
                      "[kg/(m^3 s)] Drag on grain motion = prescribed: beta of the heavy medium.");
    prm.declare_entry("Light drag coefficient", "0", Patterns::Double(0, 1e12),
                      "[kg/(m^3 s)] Drag on grain motion = prescribed: beta of the light medium.");
    prm.declare_entry("Vibration steps per period", "20", Patterns::Integer(4, 100000),
                      "[-] The time step is at most 1/(f N) while the container vibrates.");
    prm.declare_entry("Agitation pressure", "vibration", Patterns::Selection("none|vibration"),
                      "[-] The floor of the contact pressure in the mu(I) laws while the container vibrates. "
                      "With the gas carrying most of the weight, the container's acceleration makes the net "
                      "weight change sign in each period and the contact pressure vanish; the grains are then "
                      "not at rest but shaken at the floor's velocity amplitude A omega. vibration: the pressure "
                      "in the laws is at least the kinetic pressure of the heavy grains at that velocity scale, "
                      "phi rho_p (A omega)^2 / 2 (7.1 Pa for the thesis' bed; Rayleigh-Taylor/Minimum pressure "
                      "still applies if larger); none: only Minimum pressure (a mu(I) bed at a floor far below "
                      "this stalls the Stokes solver in the unloaded half-period). No effect without vibration.");
    // The spelling before the entry was shared with dem_fingering.
    prm.declare_alias("Superficial velocity", "Superficial gas velocity", true);
    prm.leave_subsection();
  }

  void FluidizationModel::parse_parameters(ParameterHandler &prm)
  {
    GasParameters::parse_parameters(prm);
    prm.enter_subsection("Fluidization");
    const std::string m = prm.get("Model");
    model = m == "none" ? Model::none : m == "prescribed" ? Model::prescribed : Model::drag;
    gravity              = prm.get_double("Gravity");
    effective_gravity    = prm.get_double("Effective gravity");
    pressure_gradient    = prm.get_double("Gas pressure gradient");
    heavy_support        = prm.get_double("Heavy support fraction");
    light_support        = prm.get_double("Light support fraction");
    const std::string d  = prm.get("Drag on grain motion");
    motion_drag = d == "none" ? MotionDrag::none : d == "prescribed" ? MotionDrag::prescribed : MotionDrag::koch_hill;
    heavy_drag  = prm.get_double("Heavy drag coefficient");
    light_drag  = prm.get_double("Light drag coefficient");
    vibration_steps_per_period = unsigned(prm.get_integer("Vibration steps per period"));
    agitation_floor            = prm.get("Agitation pressure") == "vibration";
    prm.leave_subsection();
    if (model == Model::prescribed && effective_gravity > gravity)
      throw InputError("Fluidization/Effective gravity: must be <= Gravity (" + std::to_string(gravity) +
                       " m/s^2), got " + std::to_string(effective_gravity));
    if (model == Model::prescribed && effective_gravity > 0 && pressure_gradient > 0)
      throw InputError("Fluidization: set either Effective gravity or Gas pressure gradient, not both");
  }

  void FluidizationModel::resolve_superficial_velocity(const Grains &heavy)
  {
    superficial_velocity =
      resolved_superficial_velocity(heavy.diameter, heavy.particle_density, heavy.solid_fraction, gravity);
    if (motion_drag == MotionDrag::koch_hill && !(superficial_velocity > 0))
      throw InputError("Fluidization/Drag on grain motion = koch-hill needs Superficial velocity > 0 m/s "
                       "(the slip the drag is linearised about), got " + std::to_string(superficial_velocity));
  }

  SupportFractions FluidizationModel::support_fractions(const Grains &heavy, const Grains &light) const
  {
    switch (model)
      {
        case Model::none:
          return {0.0, 0.0};
        case Model::prescribed:
          if (effective_gravity > 0)
            return {1 - effective_gravity / gravity, 1 - effective_gravity / gravity};
          if (pressure_gradient > 0)
            return {pressure_gradient / (heavy.solid_fraction * heavy.particle_density * gravity),
                    pressure_gradient / (light.solid_fraction * light.particle_density * gravity)};
          return {heavy_support, light_support};
        case Model::drag:
          return {gas_support_fraction(heavy.diameter, heavy.particle_density, heavy.solid_fraction, gravity,
                                       superficial_velocity, gas),
                  gas_support_fraction(light.diameter, light.particle_density, light.solid_fraction, gravity,
                                       superficial_velocity, gas)};
      }
    return {};
  }

  DragFriction FluidizationModel::drag_friction(const Grains &grains, const bool heavy) const
  {
    switch (motion_drag)
      {
        case MotionDrag::none:
          return {};
        case MotionDrag::prescribed:
          return {heavy ? heavy_drag : light_drag, heavy ? heavy_drag : light_drag};
        case MotionDrag::koch_hill:
          {
            const double phi = grains.solid_fraction, eps = 1 - phi;
            const double w0  = superficial_velocity / eps;
            const DragCoefficients c = koch_hill_coefficients(grains.diameter, phi, gas);
            return {phi * (c.a + c.b * w0), phi * (c.a + 2 * c.b * w0) / eps};
          }
      }
    return {};
  }

  double FluidizationModel::vibration_time_step() const
  {
    return vibration_amplitude > 0 ? 1.0 / (vibration_frequency * vibration_steps_per_period) :
                                     std::numeric_limits<double>::infinity();
  }

  double FluidizationModel::agitation_pressure(const Grains &heavy) const
  {
    if (!agitation_floor || !(vibration_amplitude > 0))
      return 0.0;
    return vibration_agitation_pressure(heavy, vibration_amplitude, vibration_frequency);
  }

  double vibration_agitation_pressure(const Grains &g, const double amplitude, const double frequency)
  {
    const double velocity = 2 * M_PI * frequency * amplitude;
    return 0.5 * g.solid_fraction * g.particle_density * velocity * velocity;
  }

  std::string FluidizationModel::describe() const
  {
    std::ostringstream s;
    s << to_string(model);
    if (model == Model::prescribed)
      {
        if (effective_gravity > 0)
          s << ": effective gravity " << effective_gravity << " m/s^2 of g = " << gravity << " m/s^2";
        else if (pressure_gradient > 0)
          s << ": gas pressure gradient " << pressure_gradient << " Pa/m in both media";
        else
          s << ": support fractions heavy " << heavy_support << ", light " << light_support;
      }
    else if (model == Model::drag)
      s << ": Koch-Hill, U = " << superficial_velocity << " m/s, gas viscosity " << gas.viscosity
        << " Pa s, density " << gas.density << " kg/m^3";
    if (motion_drag == MotionDrag::prescribed)
      s << "; drag on grain motion: heavy " << heavy_drag << ", light " << light_drag << " kg/(m^3 s)";
    else if (motion_drag == MotionDrag::koch_hill)
      s << "; drag on grain motion: Koch-Hill at U = " << superficial_velocity << " m/s, gas straight up";
    if (flow == GasFlow::darcy)
      s << "; gas flow darcy (the gas pressure solved through the bed)";
    if (vibration_amplitude > 0)
      s << "; vibration " << vibration_amplitude << " m at " << vibration_frequency << " Hz (Gamma = "
        << vibration_acceleration_ratio(gravity) << ")";
    return s.str();
  }
} // namespace granular::fluidization
