// The figures of the chute intruder scene from its two windows' series
// (segregation/chute_lift_measurement.h): the lift from the spring's mean
// extension, ΔP/P_0 and ΔT/T_0 of the CG means, the models fed by them.
#include <granular/core/errors.h>
#include <granular/segregation/buoyancy.h>
#include <granular/segregation/chute_lift_measurement.h>
#include <granular/segregation/saffman_lift.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::segregation;
using granular::InputError;

namespace
{
  // The CI chute (glass beads of 5 mm at 24°), an intruder of d_I = 2 d_p.
  ChuteLiftSetting ci_setting(double size_ratio)
  {
    return {5e-3, 2500.0, 9.81 * std::cos(24.0 * M_PI / 180.0), size_ratio, 1.0, 80.0, 6};
  }

  // 60 spring samples about `mean` (±`spread`, alternating) and ten CG
  // frames of each window with constant values.
  ChuteLiftSamples samples(double mean, double spread)
  {
    ChuteLiftSamples s;
    for (int i = 0; i < 60; ++i)
      s.extension.push_back(mean + (i % 2 ? spread : -spread));
    for (int i = 0; i < 10; ++i)
      {
        s.add(ChuteReferenceFrame{300.0, 2e-6, 0.58, 8.5, 0.44, 310.0, 320.0});
        s.add(ChuteIntruderFrame{270.0, 2.4e-6, Eigen::Vector3d::Zero()});
      }
    return s;
  }
} // namespace

TEST_CASE("The chute lift is k <z - y_0> + m_I g_y, with the CG means' relative changes")
{
  const ChuteLiftSetting setting = ci_setting(2.0);
  const double           e       = -1e-4; // the intruder sits 0.02 d below the anchor
  const ChuteLift        r       = chute_lift(samples(e, 2e-5), setting);
  const double d_I = 2 * 5e-3, weight = 2500.0 * setting.gravity_normal * M_PI / 6.0 * d_I * d_I * d_I;
  CHECK(r.weight == Approx(weight).epsilon(1e-14));
  CHECK(r.extension.mean == Approx(e).epsilon(1e-12));
  CHECK(r.spring_force == Approx(-80.0 * e).epsilon(1e-12));
  CHECK(r.lift == Approx(80.0 * e + weight).epsilon(1e-12));
  CHECK(r.lift_normalised == Approx(1.0 + 80.0 * e / weight).epsilon(1e-12));
  CHECK(r.lift_over_bed_weight == Approx(r.lift_normalised).epsilon(1e-14)); // ρ_I = ρ_p
  CHECK(r.spring_force_standard_error == Approx(0.0).margin(1e-12)); // every batch mean is e
  CHECK(r.perturbation.pressure_change == Approx(-0.1).epsilon(1e-12));
  CHECK(r.perturbation.temperature_change == Approx(0.2).epsilon(1e-12));
  CHECK(r.pressure_change_standard_error == Approx(0.0).margin(1e-12));
  CHECK(r.overburden == Approx(320.0).epsilon(1e-14));
  CHECK(r.solid_fraction == Approx(0.58).epsilon(1e-14));
  CHECK(r.lift_classic_archimedes == Approx(0.58).epsilon(1e-12)); // φ ρ_p/ρ_I
  CHECK(r.inertial_number == Approx(8.5 * 5e-3 / std::sqrt(310.0 / 2500.0)).epsilon(1e-12));
  CHECK(r.lift_model == Approx(normalised_thermal_lift(r.perturbation, 1.0)).epsilon(1e-14));
  REQUIRE(r.intruder_solid_fraction_fit);
  CHECK(r.lift_van_der_vaart);
  CHECK(r.lift_van_der_vaart_thesis_fit);
}

TEST_CASE("The chute lift has no van der Vaart figures for an intruder smaller than the bed's grains")
{
  const ChuteLift r = chute_lift(samples(0.0, 1e-5), ci_setting(0.5));
  CHECK(r.lift_normalised == Approx(1.0).epsilon(1e-12));
  CHECK(!r.intruder_solid_fraction_fit);
  CHECK(!r.lift_van_der_vaart);
}

TEST_CASE("The chute lift refuses more sub-windows than samples")
{
  ChuteLiftSetting setting = ci_setting(2.0);
  setting.sub_windows      = 20; // ten CG frames per window
  CHECK_THROWS_AS(chute_lift(samples(0.0, 1e-5), setting), InputError);
}
