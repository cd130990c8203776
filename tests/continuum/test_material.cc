// ViscosityLawMaterial on its own: the pressure floor and the chain rule
// through the continuation shear rate δ (no FE).
#include <granular/continuum/viscosity_law_material.h>
#include <granular/rheology/mu_of_i.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::continuum;

namespace
{
  ViscosityLawMaterial<2> mu_of_i_material(double minimum_pressure)
  {
    rheology::Regularization reg;
    reg.type    = rheology::RegularizationType::bercovier_engelman;
    reg.epsilon = 1e-3;
    ViscosityLawMaterial<2>::Parameters p;
    p.bulk_density     = 1470;
    p.minimum_pressure = minimum_pressure;
    p.grain_diameter   = 0.5e-3;
    p.gravity[1]       = -9.81;
    return ViscosityLawMaterial<2>(std::make_shared<rheology::MuOfI>(rheology::MuOfIParameters(), reg), p);
  }

  // Simple shear u = (rate y, 0): D_xy = rate/2, |γ̇| = rate.
  double evaluate(const ViscosityLawMaterial<2> &m, double rate, double p, double delta,
                  MaterialOutputs<2> &out)
  {
    MaterialInputs<2> in(1);
    in.strain_rate[0][0][1]      = rate / 2;
    in.pressure[0]               = p;
    in.regularization_shear_rate = delta;
    m.evaluate(in, out);
    return out.viscosity[0];
  }
} // namespace

TEST_CASE("Negative and zero pressures are floored, never NaN", "[continuum][material]")
{
  const auto         m = mu_of_i_material(0.5);
  MaterialOutputs<2> at_floor(1), below(1), negative(1);
  evaluate(m, 10.0, 0.5, 0.0, at_floor);
  evaluate(m, 10.0, 0.0, 0.0, below);
  evaluate(m, 10.0, -300.0, 0.0, negative);
  CHECK(std::isfinite(negative.viscosity[0]));
  CHECK(negative.viscosity[0] > 0);
  // Floored: the same η as at P = P_min, and no pressure derivative.
  CHECK(below.viscosity[0] == Approx(at_floor.viscosity[0]).epsilon(1e-14));
  CHECK(negative.viscosity[0] == Approx(at_floor.viscosity[0]).epsilon(1e-14));
  CHECK(negative.d_viscosity_d_pressure[0] == 0.0);
  CHECK(negative.body_force[0][1] == Approx(-1470 * 9.81));
}

TEST_CASE("Material derivatives match finite differences with continuation", "[continuum][material]")
{
  const auto m = mu_of_i_material(1e-6);
  for (const double delta : {0.0, 5.0})
    for (const double rate : {0.3, 20.0})
      {
        MaterialOutputs<2> out(1), tmp(1);
        evaluate(m, rate, 40.0, delta, out);
        // Central differences, step 1e-5 relative: truncation ~1e-10,
        // rounding ~1e-11 relative, so 1e-6 is a safe tolerance.
        const double hr = 1e-5 * rate, hp = 1e-5 * 40.0;
        const double d_rate =
          (evaluate(m, rate + hr, 40.0, delta, tmp) - evaluate(m, rate - hr, 40.0, delta, tmp)) / (2 * hr);
        const double d_p =
          (evaluate(m, rate, 40.0 + hp, delta, tmp) - evaluate(m, rate, 40.0 - hp, delta, tmp)) / (2 * hp);
        INFO("delta " << delta << ", rate " << rate);
        CHECK(out.d_viscosity_d_shear_rate[0] == Approx(d_rate).epsilon(1e-6));
        CHECK(out.d_viscosity_d_pressure[0] == Approx(d_p).epsilon(1e-6));
        // I = |γ̇| d / sqrt(P/ρ_p) with the raw rate (output diagnostic).
        CHECK(out.inertial_number[0] == Approx(rate * 0.5e-3 / std::sqrt(40.0 / 2500.0)));
      }
}
