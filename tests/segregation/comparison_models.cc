// The comparison models of thesis ch. 4–5: Jing et al. (2020), van der
// Vaart et al. (2018), Guillard et al. (2016), each against a value worked
// out by hand.
#include <granular/core/errors.h>
#include <granular/segregation/buoyancy.h>
#include <granular/segregation/guillard_lift.h>
#include <granular/segregation/jing_buoyancy.h>
#include <granular/segregation/saffman_lift.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::segregation;

namespace
{
  // d_p = 5 mm, ρ_p = 2500 kg/m³, φ = 0.55, g = 9.81 m/s² (round numbers).
  Bed bed() { return {0.55, 2500.0, 5e-3, 9.81}; }
} // namespace

TEST_CASE("Jing et al.: f(D) by hand, a bed particle floats, Archimedes for D >> 1")
{
  // D = 2: e^{−2/0.92} = e^{−2.173913} = 0.1137317, e^{−2/2.94} = e^{−0.680272} = 0.5064792;
  // (1 − 1.43 · 0.1137317)(1 + 3.55 · 0.5064792) = 0.8373637 · 2.7980010 = 2.3429444.
  CHECK(jing_size_factor(2.0) == Approx(2.3429444).epsilon(1e-7));
  // D = 1: (1 − 1.43 e^{−1.086957})(1 + 3.55 e^{−0.340136}) = 0.5177449 · 3.5264409 = 1.8257968;
  // times φ = 0.55: 1.0041883, within half a percent of a bed particle's weight.
  CHECK(jing_size_factor(1.0) * 0.55 == Approx(1.0041883).epsilon(1e-7));
  // D = 100: both exponentials below e^{−34}.
  CHECK(jing_size_factor(100.0) == Approx(1.0).epsilon(1e-13));
  // The force at D = 2: 2.3429444 · 0.55 · 2500 · 9.81 · π/6 (0.01)³
  //   = 2.3429444 · 13488.75 · 5.2359878e-7 = 1.6547497e-2 N.
  CHECK(jing_lift(bed(), {0.01, 2500.0}) == Approx(1.6547497e-2).epsilon(1e-7));
}

TEST_CASE("van der Vaart et al.: the Saffman part and the sum with buoyancy by hand")
{
  const Intruder   i{0.01, 2500.0};
  const ShearState flow{0.17, 0.49, 80.0};
  // −a_0 b_0 I √μ (d_p/d_I − 1) d_I²/d_p sgn(γ̇)
  //   = −0.24 · 130 · 0.17 · 0.7 · (0.5 − 1) · 1e-4/5e-3 · 1
  //   = −3.7128 · (−0.5) · 0.02 = 0.037128 N.
  CHECK(saffman_lift(bed(), i, flow, {}) == Approx(0.037128).epsilon(1e-12));
  // The thesis' refit b_0 = 93: 0.037128 · 93/130 = 0.0265608 N.
  CHECK(saffman_lift(bed(), i, flow, SaffmanFit::thesis()) == Approx(0.0265608).epsilon(1e-12));
  // The sign follows the shear; nothing at d_I = d_p or without shear.
  CHECK(saffman_lift(bed(), i, {0.17, 0.49, -80.0}) == Approx(-0.037128).epsilon(1e-12));
  CHECK(saffman_lift(bed(), {5e-3, 2500.0}, flow) == 0.0);
  CHECK(saffman_lift(bed(), i, {0.17, 0.49, 0.0}) == 0.0);
  // Plus (φ/φ_I) ρ_p g V_I with φ_I = 1 − 0.45 · 2^−1.35 = 1 − 0.45 · 0.3922920 = 0.8234686
  // hence 0.55/0.8234686 · 2500 · 9.81 · 5.2359878e-7 = 0.6679065 · 1.2841260e-2 = 8.576761e-3 N.
  const double phi_I = intruder_solid_fraction(bed(), i, SolidFractionFit::sheared());
  CHECK(phi_I == Approx(0.8234686).epsilon(1e-7));
  CHECK(van_der_vaart_lift(bed(), i, flow, phi_I) == Approx(0.037128 + 8.576761e-3).epsilon(1e-7));
}

TEST_CASE("The inertial number by hand")
{
  // 100 · 5e-3 / √(1000/2500) = 0.5/0.6324555 = 0.7905694.
  CHECK(inertial_number(bed(), 100.0, 1000.0) == Approx(0.7905694).epsilon(1e-7));
  CHECK(inertial_number(bed(), -100.0, 1000.0) == Approx(0.7905694).epsilon(1e-7));
}

TEST_CASE("Guillard et al.: the 2D scaling by hand, Archimedes for F = 1 and G = 0")
{
  // −π (0.02)²/4 · (1.2 · (−1000) + 0.5 · (−300)) = −3.1415927e-4 · (−1350) = 0.4241150.
  CHECK(guillard_lift(0.02, {1.2, 0.5}, -1000.0, -300.0) == Approx(0.4241150).epsilon(1e-7));
  // 𝓕 = 1, 𝓖 = 0 under a hydrostatic gradient: φ ρ_p g times the disk's area.
  const double dP_dy = -0.55 * 2500.0 * 9.81;
  CHECK(guillard_lift(0.02, {}, dP_dy, 123.0) ==
        Approx(hydrostatic_buoyancy(dP_dy, M_PI * 0.02 * 0.02 / 4)).epsilon(1e-15));
}

TEST_CASE("The comparison models reject arguments outside their ranges, naming them")
{
  using Catch::Matchers::Contains;
  const Intruder i{0.01, 2500.0};
  CHECK_THROWS_WITH(jing_size_factor(0.0), Contains("size ratio d_I/d_p"));
  CHECK_THROWS_WITH(jing_size_factor(2.0, {1.43, 3.55, 0.0, 2.94}), Contains("Jing fit a1"));
  CHECK_THROWS_WITH(saffman_lift(bed(), i, {-0.1, 0.49, 80.0}), Contains("inertial number I"));
  CHECK_THROWS_WITH(saffman_lift(bed(), i, {0.17, -0.49, 80.0}), Contains("friction coefficient mu"));
  CHECK_THROWS_WITH(saffman_lift(bed(), i, {0.17, 0.49, NAN}), Contains("shear rate"));
  CHECK_THROWS_WITH(inertial_number(bed(), 100.0, 0.0), Contains("pressure") && Contains("(0, inf) Pa"));
  CHECK_THROWS_WITH(van_der_vaart_lift(bed(), i, {}, 1.2), Contains("intruder solid fraction"));
  CHECK_THROWS_WITH(guillard_lift(-0.02, {}, -1000.0, 0.0), Contains("intruder diameter"));
  CHECK_THROWS_WITH(guillard_lift(0.02, {NAN, 0.0}, -1000.0, 0.0), Contains("pressure factor F"));
  CHECK_THROWS_WITH(guillard_lift(0.02, {}, -1000.0, INFINITY), Contains("shear-stress gradient"));
}
