// The two-phase material: two rheology laws mixed by the phase value. See
// the header for the mixing rules and why the solution pressure is the
// contact pressure.
#include <granular/continuum/two_phase_material.h>
#include <granular/core/errors.h>

#include <algorithm>
#include <cmath>

namespace granular::continuum
{
  std::string to_string(const MixingRule rule)
  {
    switch (rule)
      {
        case MixingRule::arithmetic:
          return "arithmetic";
        case MixingRule::harmonic:
          return "harmonic";
        case MixingRule::geometric:
          return "geometric";
      }
    return "?";
  }

  MixingRule mixing_rule_from_string(const std::string &name, const std::string &entry)
  {
    for (const MixingRule r : {MixingRule::arithmetic, MixingRule::harmonic, MixingRule::geometric})
      if (name == to_string(r))
        return r;
    throw InputError(entry + ": unknown mixing rule '" + name + "' (allowed: arithmetic, harmonic, geometric)");
  }

  Mixed mix(const MixingRule rule, const double c, const double a, const double b)
  {
    switch (rule)
      {
        case MixingRule::arithmetic:
          return {c * a + (1 - c) * b, c, 1 - c};
        case MixingRule::harmonic:
          {
            const double v = 1.0 / (c / a + (1 - c) / b);
            return {v, c * v * v / (a * a), (1 - c) * v * v / (b * b)};
          }
        case MixingRule::geometric:
          {
            const double v = std::pow(a, c) * std::pow(b, 1 - c);
            return {v, c * v / a, (1 - c) * v / b};
          }
      }
    return {};
  }

  namespace
  {
    void validate(const Medium &m, const std::string &name)
    {
      if (!m.law)
        throw InputError(name + " medium: no rheology law given");
      if (!(m.bulk_density > 0) || !std::isfinite(m.bulk_density))
        throw InputError(name + " medium: bulk density must be > 0 [kg/m^3], got " + std::to_string(m.bulk_density));
      if (!(m.support_fraction >= 0) || !std::isfinite(m.support_fraction))
        throw InputError(name + " medium: gas support fraction must be >= 0, got " +
                         std::to_string(m.support_fraction));
      if (!(m.drag_lateral >= 0) || !(m.drag_vertical >= 0) || !std::isfinite(m.drag_lateral) ||
          !std::isfinite(m.drag_vertical))
        throw InputError(name + " medium: drag coefficients must be >= 0 [kg/(m^3 s)], got " +
                         std::to_string(m.drag_lateral) + " and " + std::to_string(m.drag_vertical));
      if (m.grain_diameter < 0 || !(m.particle_density > 0))
        throw InputError(name + " medium: grain diameter must be >= 0 [m] and particle density > 0 [kg/m^3]");
    }
  } // namespace

  template <int dim>
  TwoPhaseMaterial<dim>::TwoPhaseMaterial(const Parameters &parameters) : prm(parameters)
  {
    validate(prm.heavy, "Heavy");
    validate(prm.light, "Light");
    if (!(prm.vibration_amplitude >= 0) || !(prm.vibration_frequency >= 0) ||
        !std::isfinite(prm.vibration_amplitude * prm.vibration_frequency))
      throw InputError("Vibration amplitude and frequency must be >= 0 and finite, got " +
                       std::to_string(prm.vibration_amplitude) + " m, " + std::to_string(prm.vibration_frequency) +
                       " Hz");
    if (!(prm.minimum_pressure > 0))
      throw InputError("Minimum pressure must be > 0 [Pa], got " + std::to_string(prm.minimum_pressure));
  }

  template <int dim>
  void TwoPhaseMaterial<dim>::evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const
  {
    if (in.composition.size() != in.size())
      throw NumericalFailure("TwoPhaseMaterial: no phase values at the evaluation points (phase field not attached)");
    out.resize(in.size());
    const Medium &H = prm.heavy, &L = prm.light;
    // The vertical is along gravity (the box's last axis when g = 0).
    dealii::Tensor<1, dim> up;
    up[dim - 1] = 1.0;
    if (prm.gravity.norm() > 0)
      up = -prm.gravity / prm.gravity.norm();
    const bool has_drag = H.drag_lateral > 0 || H.drag_vertical > 0 || L.drag_lateral > 0 || L.drag_vertical > 0;
    // −ẍ_c of the container x_c = A sin(ω t): A ω² sin(ω t) along up.
    const double omega = 2 * M_PI * prm.vibration_frequency;
    const double container_frame_acceleration =
      prm.vibration_amplitude * omega * omega * std::sin(omega * in.time);
    for (unsigned int q = 0; q < in.size(); ++q)
      {
        const double   c = std::clamp(in.composition[q], 0.0, 1.0);
        const LawPoint point(in.strain_rate[q], in.pressure[q], in.regularization_shear_rate, prm.minimum_pressure);
        const rheology::ViscosityOutput vh = H.law->evaluate({point.rate_law, point.pressure_law});
        const rheology::ViscosityOutput vl = L.law->evaluate({point.rate_law, point.pressure_law});
        const Mixed eta = mix(prm.viscosity_mixing, c, vh.eta, vl.eta);
        out.viscosity[q] = eta.value;
        out.d_viscosity_d_shear_rate[q] =
          point.d_eta_d_rate(eta.d_a * vh.d_eta_d_shear_rate + eta.d_b * vl.d_eta_d_shear_rate);
        out.d_viscosity_d_pressure[q] =
          point.d_eta_d_pressure(eta.d_a * vh.d_eta_d_pressure + eta.d_b * vl.d_eta_d_pressure);
        out.density[q] = mix(prm.density_mixing, c, H.bulk_density, L.bulk_density).value;
        // The net weight may vanish or change sign (a medium the gas
        // pushes up): it mixes arithmetically, the volume average.
        const double w_H = (1 - H.support_fraction) * H.bulk_density;
        const double w_L = (1 - L.support_fraction) * L.bulk_density;
        out.body_force[q] = (c * w_H + (1 - c) * w_L) * prm.gravity;
        if (container_frame_acceleration != 0)
          out.body_force[q] += out.density[q] * container_frame_acceleration * up; // the inertia's density
        if (has_drag)
          {
            // Drag adds by volume, like the weights. Only a vertical
            // gravity along an axis is supported (the drag is diagonal).
            const double lateral  = c * H.drag_lateral + (1 - c) * L.drag_lateral;
            const double vertical = c * H.drag_vertical + (1 - c) * L.drag_vertical;
            for (unsigned int k = 0; k < dim; ++k)
              out.drag[q][k] = lateral + (vertical - lateral) * up[k] * up[k];
          }
        const double d   = c * H.grain_diameter + (1 - c) * L.grain_diameter;
        const double rho = c * H.particle_density + (1 - c) * L.particle_density;
        out.inertial_number[q] = d > 0 ? point.rate * d / std::sqrt(point.pressure_law / rho) : 0.0;
      }
  }

  template class TwoPhaseMaterial<2>;
  template class TwoPhaseMaterial<3>;
} // namespace granular::continuum
