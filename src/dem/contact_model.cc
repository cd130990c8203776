#include <granular/dem/contact_model.h>
#include <granular/dem/contact_registry.h>

#include "contact_law.h"

#include <cmath>

namespace granular::dem
{
  ContactModel::ContactModel(const ContactModelKeywords &k)
    : names(k)
    , normal_model(make_normal_model(k.normal))
    , damping_model(make_damping_model(k.damping))
    , tangential_model(make_tangential_model(k.tangential))
    , friction_model(make_friction_model(k.friction))
  {}

  void ContactModel::prepare(PairCoefficients &c) const
  {
    damping_model->prepare(c);
    tangential_model->prepare(c);
  }

  ContactForce ContactModel::compute(const ContactGeometry &g, const PairCoefficients &c,
                                     Vector3 &history, double dt) const
  {
    return ContactLaw<NormalModel, DampingModel, TangentialModel, FrictionModel>{
      *normal_model, *damping_model, *tangential_model, *friction_model}
      .compute(g, c, history, dt);
  }
} // namespace granular::dem
