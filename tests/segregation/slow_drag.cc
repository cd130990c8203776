// Slow-regime drag and the convective lift of thesis Eq. 4.5 and 4.14.
#include <granular/core/errors.h>
#include <granular/segregation/buoyancy.h>
#include <granular/segregation/slow_drag.h>

#include <catch2/catch.hpp>

using namespace granular::segregation;

namespace
{
  Bed vibrated_bed() { return {0.62, 2240.0, 3.5e-3, 9.81}; }
} // namespace

TEST_CASE("Slow-regime drag against a hand-computed value, zero at the surface")
{
  const Bed      bed = vibrated_bed();
  const Intruder i{5 * 3.5e-3, 2240.0};
  // β ρ_p g (y_b − y) d_I² = 0.59 · 2240 · 9.81 · (0.095 − 0.050) · 0.0175²
  //   = 1321.6 · 9.81 = 12964.896; · 0.045 = 583.42032; · 3.0625e-4 = 0.178672473 N (exact in decimals).
  CHECK(slow_regime_drag(bed, i, slow_drag_coefficient_thesis, 0.095, 0.050) ==
        Approx(0.178672473).epsilon(1e-12));
  CHECK(slow_regime_drag(bed, i, slow_drag_coefficient_thesis, 0.095, 0.095) == 0.0);
  // Linear in the depth and quadratic in d_I: doubling both multiplies by 8.
  CHECK(slow_regime_drag(bed, {2 * i.diameter, 2240.0}, 0.59, 0.095, 0.005) ==
        Approx(8 * 0.178672473).epsilon(1e-12));
}

TEST_CASE("Albert's drag coefficient B sqrt(32 pi^2 / (27 e^2))")
{
  // e = 1: π √(32/27) = 3.14159265 · 1.08866211 = 3.42013288.
  CHECK(albert_drag_coefficient(1.0, 1.0) == Approx(3.42013288).epsilon(1e-8));
  // B = 0.5, e = 0.9: 0.5 · 3.42013288 / 0.9 = 1.90007382.
  CHECK(albert_drag_coefficient(0.5, 0.9) == Approx(1.90007382).epsilon(1e-8));
}

TEST_CASE("Convective lift is buoyancy plus drag and does not depend on the intruder density")
{
  const Bed      bed = vibrated_bed();
  const Intruder light{0.0175, 500.0}, heavy{0.0175, 7800.0};
  const double   phi_I = intruder_solid_fraction(bed, light);
  const double   lift  = convective_lift(bed, light, phi_I, 0.59, 0.095, 0.05);
  CHECK(lift == Approx(generalised_archimedean_buoyancy(bed, light, phi_I) + 0.178672473).epsilon(1e-12));
  CHECK(convective_lift(bed, heavy, phi_I, 0.59, 0.095, 0.05) == Approx(lift).epsilon(1e-15));
}

TEST_CASE("Slow-regime drag rejects arguments outside their ranges, naming them")
{
  using Catch::Matchers::Contains;
  const Bed      bed = vibrated_bed();
  const Intruder i{0.0175, 2240.0};
  CHECK_THROWS_WITH(slow_regime_drag(bed, i, -0.1, 0.095, 0.05), Contains("drag coefficient beta"));
  CHECK_THROWS_WITH(slow_regime_drag(bed, i, 0.59, 0.095, 0.1),
                    Contains("intruder depth y_b - y") && Contains("[0, inf) m"));
  CHECK_THROWS_WITH(slow_regime_drag(bed, i, 0.59, NAN, 0.05), Contains("bed height"));
  CHECK_THROWS_WITH(albert_drag_coefficient(0.0, 0.9), Contains("packing constant B"));
  CHECK_THROWS_WITH(albert_drag_coefficient(1.0, 1.5), Contains("restitution coefficient e"));
  CHECK_THROWS_AS(convective_lift(bed, i, 1.5, 0.59, 0.095, 0.05), granular::InputError);
}
