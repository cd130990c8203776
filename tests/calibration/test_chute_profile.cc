// The bulk of a chute profile (chute_profile.h) on synthetic profiles whose
// answers are known by hand: the φ_b/2 crossing of a step, the bulk φ, and
// the friction and hydrostatic check of an exact hydrostatic, uniformly
// sheared layer.
#include <granular/calibration/chute_profile.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::calibration;

namespace
{
  /// φ = 0.58 up to z = 10, 0 above, points 0.25 apart over [0, 12]; a
  /// hydrostatic σ_zz of a layer with surface h = 10.125 at θ, τ = tanθ σ_zz,
  /// P = σ_zz, γ̇ = 1.
  ChuteProfile step_profile(double rho, double g, double theta)
  {
    ChuteProfile p;
    for (int k = 0; k <= 48; ++k)
      {
        const double z    = 0.25 * k;
        const double phi  = z <= 10.0 ? 0.58 : 0.0;
        const double szz  = rho * 0.58 * g * std::cos(theta) * std::max(0.0, 10.125 - z);
        p.z.push_back(z);
        p.solid_fraction.push_back(phi);
        p.velocity.push_back(z);
        p.normal_stress.push_back(szz);
        p.shear_stress.push_back(std::tan(theta) * szz);
        p.pressure.push_back(szz);
        p.shear_rate.push_back(1.0);
      }
    return p;
  }
} // namespace

TEST_CASE("crossing_from_above interpolates the first crossing from the top", "[calibration][chute]")
{
  const std::vector<double> z{0, 1, 2, 3}, phi{0.6, 0.6, 0.2, 0.0};
  CHECK(crossing_from_above(z, phi, 0.3) == Approx(1.75).epsilon(1e-14));
  // Never reached from above: the top of the profile.
  CHECK(crossing_from_above(z, phi, 0.7) == 3.0);
}

TEST_CASE("chute_free_surface finds phi_b and h = where phi falls to phi_b / 2", "[calibration][chute]")
{
  const ChuteProfile p = step_profile(2500, 9.81, 0.4);
  // From a poor guess (h = 8, φ = 0.5): φ_b over [3, h - 3] is 0.58, and
  // φ falls through 0.29 halfway between the points at 10 and 10.25.
  const ChuteSurface s = chute_free_surface(p, 0.0, 3.0, 8.0, 0.5);
  REQUIRE(s.found);
  CHECK(s.solid_fraction == Approx(0.58).epsilon(1e-14));
  CHECK(s.height == Approx(10.125).epsilon(1e-14));
  // Margins that leave no point between them: not found, the guess kept.
  const ChuteSurface none = chute_free_surface(p, 0.0, 5.0, 8.0, 0.5);
  CHECK_FALSE(none.found);
  CHECK(none.height == 8.0);
  CHECK(none.solid_fraction == 0.5);
}

TEST_CASE("chute_bulk of a hydrostatic uniformly sheared layer", "[calibration][chute]")
{
  const double       rho = 2500, g = 9.81, theta = 0.4;
  const ChuteProfile p   = step_profile(rho, g, theta);
  const ChuteSurface s   = chute_free_surface(p, 0.0, 3.0, 8.0, 0.5);
  rheology::MuOfIParameters law;
  const double              d = 1e-3;
  const ChuteBulk           b = chute_bulk(p, s, 0.0, 3.0, d, rho, g, theta, law);
  CHECK(b.friction_normal == Approx(std::tan(theta)).epsilon(1e-12));
  CHECK(b.friction_pressure == Approx(std::tan(theta)).epsilon(1e-12));
  CHECK(b.hydrostatic_error < 1e-12);
  // I = γ̇ d / sqrt(P/ρ) averaged over the bulk points z = 3, 3.25, ..., 7.
  double I = 0, residual = 0;
  int    n = 0;
  for (double z = 3.0; z <= 7.0 + 1e-12; z += 0.25, ++n)
    {
      const double Iz = d / std::sqrt(0.58 * g * std::cos(theta) * (10.125 - z));
      I += Iz;
      residual += std::tan(theta) - law.friction(Iz);
    }
  CHECK(n == 17);
  CHECK(b.inertial_number == Approx(I / n).epsilon(1e-12));
  CHECK(b.friction_residual == Approx(residual / n).epsilon(1e-9));
}
