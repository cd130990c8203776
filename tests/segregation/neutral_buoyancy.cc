// The neutral-buoyancy limit of the thermal lift model (thesis Fig. 5.13).
#include <granular/core/errors.h>
#include <granular/segregation/neutral_buoyancy.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::segregation;

TEST_CASE("At the returned density ratio lift and weight balance")
{
  for (double dP = -0.4; dP <= 0.5; dP += 0.1)
    for (double dT = -0.6; dT <= 0.4; dT += 0.1)
      {
        const ThermalPerturbation p{dP, dT};
        const auto                ratio = neutral_density_ratio(p);
        if (!ratio)
          {
            // Only where the lift itself is not upward.
            CHECK(std::exp(-dT + dP) >= 2.0);
            continue;
          }
        CHECK(std::abs(net_thermal_lift(p, *ratio)) <= 1e-10);
        CHECK(std::abs(normalised_thermal_lift(p, *ratio) - 1.0) <= 1e-10);
        // The same in newtons: the lift on an intruder of that density holds
        // up its weight (a 2·5 mm intruder in a 5 mm, 2500 kg/m³ bed).
        const Bed      bed{0.55, 2500.0, 5e-3, 9.81};
        const Intruder i{1e-2, *ratio * bed.particle_density};
        CHECK(std::abs(thermal_lift(p, bed, i) - i.weight(bed)) <= 1e-10 * i.weight(bed));
        // Lighter rises, heavier sinks.
        CHECK(net_thermal_lift(p, 0.9 * *ratio) > 0);
        CHECK(net_thermal_lift(p, 1.1 * *ratio) < 0);
      }
}

TEST_CASE("No floating density where the disturbance is too strong")
{
  // e^{ΔP/P_0} = e^{0.7} = 2.014 > 2: the lift points down.
  CHECK_FALSE(neutral_density_ratio({0.7, 0.0}).has_value());
  // Undisturbed: a bed particle floats.
  CHECK(*neutral_density_ratio({}) == 1.0);
}

TEST_CASE("The curve over d_I/d_p from a supplied disturbance")
{
  // A made-up disturbance shaped like Fig. 5.9: a pressure deficit that
  // vanishes for large intruders and a cooling that grows with them.
  const auto disturbance = [](double D) {
    return ThermalPerturbation{-0.3 * std::exp(-(D - 1.0)), -0.05 * (D - 1.0)};
  };
  const std::vector<double> sizes{1.0, 1.5, 2.0, 4.0, 8.0};
  const auto                curve = neutral_buoyancy_curve(sizes, disturbance);
  REQUIRE(curve.size() == sizes.size());
  for (std::size_t k = 0; k < sizes.size(); ++k)
    {
      CHECK(curve[k].size_ratio == sizes[k]);
      REQUIRE(curve[k].density_ratio.has_value());
      CHECK(std::abs(net_thermal_lift(disturbance(sizes[k]), *curve[k].density_ratio)) <= 1e-10);
    }
  // D = 1: exponent 0 − 0.3 = −0.3, 2 − e^{−0.3} = 2 − 0.7408182 = 1.2591818.
  CHECK(*curve[0].density_ratio == Approx(1.2591818).epsilon(1e-7));
  // D = 8: exponent 0.35 − 0.3 e^{−7} = 0.35 − 0.0002736 = 0.3497264,
  // 2 − e^{0.3497264} = 2 − 1.4186794 = 0.5813206: a large intruder floats
  // only if lighter than the bed particles.
  CHECK(*curve[4].density_ratio == Approx(0.5813206).epsilon(1e-6));
}

TEST_CASE("The neutral-buoyancy functions reject bad arguments")
{
  using Catch::Matchers::Contains;
  const auto none = [](double) { return ThermalPerturbation{}; };
  CHECK_THROWS_WITH(neutral_buoyancy_curve({1.0, -2.0}, none), Contains("size ratio d_I/d_p"));
  CHECK_THROWS_WITH(net_thermal_lift({}, -1.0), Contains("density ratio"));
  CHECK_THROWS_AS(neutral_density_ratio({NAN, 0.0}), granular::InputError);
  // An empty callable is the caller's bug.
  CHECK_THROWS_AS(neutral_buoyancy_curve({1.0}, {}), granular::InternalError);
}
