// The single-phase material: one viscosity law, uniform density, uniform
// gravity. See the header for the pressure floor and the continuation δ.
#include <granular/continuum/viscosity_law_material.h>
#include <granular/core/errors.h>

#include <cmath>

namespace granular::continuum
{
  template <int dim>
  ViscosityLawMaterial<dim>::ViscosityLawMaterial(std::shared_ptr<const rheology::ViscosityLaw> law,
                                                  const Parameters &parameters)
    : law(std::move(law)), prm(parameters)
  {
    if (!this->law)
      throw InputError("ViscosityLawMaterial: no viscosity law given");
    if (!(prm.bulk_density > 0))
      throw InputError("Bulk density must be > 0 [kg/m^3], got " + std::to_string(prm.bulk_density));
    if (!(prm.minimum_pressure > 0))
      throw InputError("Minimum pressure must be > 0 [Pa], got " + std::to_string(prm.minimum_pressure));
    if (prm.grain_diameter < 0 || !(prm.particle_density > 0))
      throw InputError("Grain diameter must be >= 0 [m] and particle density > 0 [kg/m^3]");
  }

  template <int dim>
  void ViscosityLawMaterial<dim>::evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const
  {
    out.resize(in.size());
    for (unsigned int q = 0; q < in.size(); ++q)
      {
        const LawPoint point(in.strain_rate[q], in.pressure[q], in.regularization_shear_rate, prm.minimum_pressure);
        const rheology::ViscosityOutput v = law->evaluate({point.rate_law, point.pressure_law});
        out.density[q]                  = prm.bulk_density;
        out.viscosity[q]                = v.eta;
        out.d_viscosity_d_shear_rate[q] = point.d_eta_d_rate(v.d_eta_d_shear_rate);
        out.d_viscosity_d_pressure[q]   = point.d_eta_d_pressure(v.d_eta_d_pressure);
        out.body_force[q]               = prm.bulk_density * prm.gravity;
        out.inertial_number[q]          = prm.grain_diameter > 0 ? point.rate * prm.grain_diameter /
                                                                    std::sqrt(point.pressure_law / prm.particle_density) :
                                                                  0.0;
      }
  }

  template class ViscosityLawMaterial<2>;
  template class ViscosityLawMaterial<3>;
} // namespace granular::continuum
