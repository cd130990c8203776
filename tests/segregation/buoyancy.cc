// The three buoyancy forms of thesis ch. 4: their limits and their agreement
// under a hydrostatic pressure.
#include <granular/core/errors.h>
#include <granular/segregation/buoyancy.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::segregation;
using granular::InputError;

namespace
{
  // The thesis' vibrated bed (§4.3–4.4): glass, mean d_p = 3.5 mm, φ = 0.62.
  Bed vibrated_bed() { return {0.62, 2240.0, 3.5e-3, 9.81}; }

  Intruder same_density(const Bed &bed, double size_ratio)
  {
    return {size_ratio * bed.particle_diameter, bed.particle_density};
  }

  double weight_normalised_buoyancy(const Bed &bed, double size_ratio, const SolidFractionFit &fit)
  {
    const Intruder i = same_density(bed, size_ratio);
    return generalised_archimedean_buoyancy(bed, i, intruder_solid_fraction(bed, i, fit)) / i.weight(bed);
  }
} // namespace

TEST_CASE("Generalised buoyancy holds a bed particle up exactly: F_b = m_I g at d_I = d_p")
{
  const Bed bed = vibrated_bed();
  for (const SolidFractionFit fit : {SolidFractionFit::vibrated(), SolidFractionFit::sheared()})
    {
      CHECK(intruder_solid_fraction(bed, same_density(bed, 1.0), fit) == Approx(0.62).epsilon(1e-15));
      // φ/φ_I = 1 up to rounding of one product and one quotient.
      CHECK(weight_normalised_buoyancy(bed, 1.0, fit) == Approx(1.0).epsilon(1e-14));
    }
}

TEST_CASE("Generalised buoyancy falls to the classic phi for d_I >> d_p, monotonically")
{
  const Bed bed = vibrated_bed();
  for (const SolidFractionFit fit : {SolidFractionFit::vibrated(), SolidFractionFit::sheared()})
    {
      double previous = weight_normalised_buoyancy(bed, 1.0, fit);
      for (double D = 1.25; D <= 1e4; D *= 1.25)
        {
          const double ratio = weight_normalised_buoyancy(bed, D, fit);
          CHECK(ratio < previous);
          CHECK(ratio > bed.solid_fraction);
          previous = ratio;
        }
      // The excess over φ is φ(1−φ)D^c/φ_I ≤ 0.62·0.38·1e4^(−1.2)/0.99 =
      // 3.8e-6 at D = 1e4 (c = −1.2; less for −1.35): within 1e-5 of φ.
      CHECK(previous == Approx(bed.solid_fraction).epsilon(1e-5));
    }
  // At the thesis' largest vibrated intruder, d_I = 12 d_p (c = −1.2):
  // 12^−1.2 = exp(−1.2 ln 12) = exp(−2.981888) = 0.0506970,
  // φ_I = 1 − 0.38 · 0.0506970 = 0.9807351, φ/φ_I = 0.62/0.9807351 = 0.6321788.
  CHECK(weight_normalised_buoyancy(bed, 12.0, SolidFractionFit::vibrated()) ==
        Approx(0.6321788).epsilon(1e-6));
}

TEST_CASE("Classic Archimedes is phi rho_p g V_I")
{
  const Bed      bed = vibrated_bed();
  const Intruder i{0.01, 7800.0};
  // V_I = π/6 · (0.01 m)³ = 5.2359878e-7 m³;
  // 0.62 · 2240 kg/m³ · 9.81 m/s² = 13624.128 N/m³; times V_I = 7.1335767e-3 N.
  CHECK(classic_archimedean_buoyancy(bed, i) == Approx(7.1335767e-3).epsilon(1e-7));
  // ... and does not depend on the intruder's density.
  CHECK(classic_archimedean_buoyancy(bed, {0.01, 10.0}) ==
        Approx(classic_archimedean_buoyancy(bed, i)).epsilon(1e-15));
}

TEST_CASE("The hydrostatic form under dP/dy = -phi rho_p g equals both Archimedean forms")
{
  const Bed      bed = vibrated_bed();
  const Intruder i   = same_density(bed, 5.0);
  // Hydrostatic P(y) = φ ρ_p g (h − y), y up.
  const double dP_dy = -bed.bulk_density() * bed.gravity;
  // Over the intruder's own volume: the classic form.
  CHECK(hydrostatic_buoyancy(dP_dy, i.volume()) ==
        Approx(classic_archimedean_buoyancy(bed, i)).epsilon(1e-14));
  // Over its Voronoi volume Ṽ_I = V_I/φ_I: the generalised form (Eq. 4.4's
  // first line against its last).
  const double phi_I = intruder_solid_fraction(bed, i);
  CHECK(hydrostatic_buoyancy(dP_dy, i.volume() / phi_I) ==
        Approx(generalised_archimedean_buoyancy(bed, i, phi_I)).epsilon(1e-14));
  // A pressure growing upward pushes down.
  CHECK(hydrostatic_buoyancy(-dP_dy, i.volume()) < 0);
}

TEST_CASE("The intruder solid fraction from a measured Voronoi volume")
{
  const Intruder i{0.01, 2500.0};
  CHECK(intruder_solid_fraction(i, i.volume() / 0.8) == Approx(0.8).epsilon(1e-15));
  CHECK(intruder_solid_fraction(i, i.volume()) == Approx(1.0).epsilon(1e-15));
  // A Voronoi cell smaller than the sphere it holds is impossible.
  CHECK_THROWS_AS(intruder_solid_fraction(i, 0.99 * i.volume()), InputError);
}

TEST_CASE("Buoyancy rejects arguments outside their ranges, naming them")
{
  using Catch::Matchers::Contains;
  const Bed      bed = vibrated_bed();
  const Intruder i   = same_density(bed, 3.0);
  Bed            b   = bed;
  b.solid_fraction   = 1.2;
  CHECK_THROWS_WITH(classic_archimedean_buoyancy(b, i), Contains("bed solid fraction") && Contains("(0, 1]"));
  b                  = bed;
  b.particle_density = -1.0;
  CHECK_THROWS_WITH(classic_archimedean_buoyancy(b, i), Contains("bed particle density"));
  b         = bed;
  b.gravity = 0.0;
  CHECK_THROWS_WITH(classic_archimedean_buoyancy(b, i), Contains("gravity"));
  CHECK_THROWS_WITH(classic_archimedean_buoyancy(bed, {NAN, 2500.0}), Contains("intruder diameter"));
  CHECK_THROWS_WITH(classic_archimedean_buoyancy(bed, {0.01, 0.0}), Contains("intruder density"));
  CHECK_THROWS_WITH(generalised_archimedean_buoyancy(bed, i, 0.0), Contains("intruder solid fraction"));
  CHECK_THROWS_WITH(intruder_solid_fraction(bed, i, {0.5}), Contains("exponent c"));
  CHECK_THROWS_WITH(intruder_solid_fraction(bed, same_density(bed, 0.5)),
                    Contains("size ratio d_I/d_p") && Contains("[1, inf)"));
  CHECK_THROWS_WITH(hydrostatic_buoyancy(INFINITY, 1e-6), Contains("pressure gradient"));
  CHECK_THROWS_WITH(hydrostatic_buoyancy(-1e4, 0.0), Contains("volume"));
  CHECK_THROWS_AS(intruder_solid_fraction(i, -1.0), InputError);
}
