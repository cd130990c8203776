// Chapter 5's lift from the intruder's pressure and temperature disturbance
// (thesis Eq. 5.18–5.33).
#include <granular/core/errors.h>
#include <granular/segregation/thermal_lift.h>

#include <catch2/catch.hpp>

using namespace granular::segregation;

namespace
{
  // The thesis' chute (§5.3): d_p = 5 mm glass, φ = 0.55, θ = 25°.
  Bed chute_bed() { return {0.55, 2500.0, 5e-3, 9.81 * 0.9063077870366499}; }
} // namespace

TEST_CASE("No disturbance and equal densities: the lift is the intruder's weight")
{
  const ThermalPerturbation none{};
  CHECK(density_change(none) == 1.0);
  CHECK(normalised_thermal_lift(none, 1.0) == 1.0);
  const Bed      bed = chute_bed();
  const Intruder i{2 * bed.particle_diameter, bed.particle_density};
  CHECK(thermal_lift(none, bed, i) == Approx(i.weight(bed)).epsilon(1e-15));
  CHECK(net_buoyancy_force(none, bed, i) == 0.0);
}

TEST_CASE("Lift falls with the pressure excess and rises with the temperature excess")
{
  // d/dx of 2 − e^{−ΔT/T_0 + ΔP/P_0}: −e^{…} in ΔP/P_0, +e^{…} in ΔT/T_0.
  for (double density_ratio : {0.5, 1.0, 3.0})
    for (double other = -0.5; other <= 0.5; other += 0.25)
      {
        double by_pressure = normalised_thermal_lift({-0.6, other}, density_ratio);
        double by_heat     = normalised_thermal_lift({other, -0.6}, density_ratio);
        for (double x = -0.55; x <= 0.6; x += 0.05)
          {
            const double p = normalised_thermal_lift({x, other}, density_ratio);
            const double t = normalised_thermal_lift({other, x}, density_ratio);
            CHECK(p < by_pressure);
            CHECK(t > by_heat);
            by_pressure = p;
            by_heat     = t;
          }
      }
  // The thesis' reading of Fig. 5.9: cooling alone sinks, a pressure deficit
  // alone lifts.
  CHECK(normalised_thermal_lift({0.0, -0.2}, 1.0) < 1.0);
  CHECK(normalised_thermal_lift({-0.2, 0.0}, 1.0) > 1.0);
}

TEST_CASE("The lift from coarse-grained fields against a hand-computed value")
{
  // Thesis-like numbers at d_I = 1.5 d_p (Fig. 5.11: mean P = 987 Pa against
  // the hydrostatic 1153 Pa), with a 20 % cooling:
  //   ΔP/P_0 = (987 − 1153)/1153 = −0.1439722, ΔT/T_0 = (0.8 − 1)/1 = −0.2,
  //   exponent = 0.2 − 0.1439722 = 0.0560278, e^… = 1.0576270,
  //   2 − 1.0576270 = 0.9423730; for ρ_I/ρ_p = 1.5: 0.9423730/1.5 = 0.6282486.
  const CoarseGrainedState reference{1153.0, 1e-5}, with_intruder{987.0, 0.8e-5};
  const ThermalPerturbation p = thermal_perturbation(reference, with_intruder);
  CHECK(p.pressure_change == Approx(-0.1439722).epsilon(1e-6));
  CHECK(p.temperature_change == Approx(-0.2).epsilon(1e-14));
  CHECK(normalised_thermal_lift(reference, with_intruder, 1.0) == Approx(0.9423730).epsilon(1e-7));
  CHECK(normalised_thermal_lift(reference, with_intruder, 1.5) == Approx(0.6282486).epsilon(1e-7));
}

TEST_CASE("The lift force is the normalised lift times the weight, whatever the intruder density")
{
  const Bed                 bed = chute_bed();
  const ThermalPerturbation p{-0.1, -0.3};
  for (double rho_I : {250.0, 2500.0, 7800.0})
    {
      const Intruder i{3 * bed.particle_diameter, rho_I};
      CHECK(thermal_lift(p, bed, i) ==
            Approx(normalised_thermal_lift(p, i.density_ratio(bed)) * i.weight(bed)).epsilon(1e-14));
      // Eq. 5.29–5.31 with a = φ: F_lift = F_nb/φ + ρ_p g V_I.
      CHECK(thermal_lift(p, bed, i) ==
            Approx(net_buoyancy_force(p, bed, i) / bed.solid_fraction +
                   bed.particle_density * bed.gravity * i.volume())
              .epsilon(1e-14));
    }
}

TEST_CASE("The thermal lift rejects arguments outside their ranges, naming them")
{
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(thermal_perturbation({0.0, 1e-5}, {900.0, 1e-5}), Contains("reference pressure P_0"));
  CHECK_THROWS_WITH(thermal_perturbation({1153.0, -1.0}, {900.0, 1e-5}),
                    Contains("reference temperature T_0") && Contains("(0, inf) J"));
  CHECK_THROWS_WITH(thermal_perturbation({1153.0, 1e-5}, {-5.0, 1e-5}),
                    Contains("pressure with the intruder P_1"));
  CHECK_THROWS_WITH(thermal_perturbation({1153.0, 1e-5}, {900.0, NAN}),
                    Contains("temperature with the intruder T_1"));
  CHECK_THROWS_WITH(normalised_thermal_lift(ThermalPerturbation{}, 0.0), Contains("density ratio"));
  CHECK_THROWS_WITH(density_change({NAN, 0.0}), Contains("pressure change"));
  CHECK_THROWS_WITH(density_change({0.0, INFINITY}), Contains("temperature change"));
  CHECK_THROWS_AS(thermal_lift({}, chute_bed(), {0.0, 2500.0}), granular::InputError);
}
