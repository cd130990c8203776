// The Bagnold fit of a chute profile (bagnold_fit.h): an exact Bagnold
// profile is recovered, the window is honoured, and I follows from A.
#include <granular/calibration/bagnold_fit.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::calibration;

TEST_CASE("fit_bagnold_profile recovers u_0 and A of an exact profile", "[calibration][bagnold]")
{
  const double        z_base = 0.01, H = 0.05, u0 = 0.02, A = 0.45;
  std::vector<double> z, u;
  for (int k = 0; k <= 80; ++k)
    {
      z.push_back(k * 1e-3);
      u.push_back(u0 + A * bagnold_shape(z.back(), z_base, H));
    }
  // Points below the base (u = u_0 + A (1 - 1.5^...)) are outside the window.
  const BagnoldFit f = fit_bagnold_profile(z, u, z_base, H, z_base + 4.5e-3, z_base + H - 4.5e-3);
  REQUIRE(f.converged);
  CHECK(f.n_points == 41);
  CHECK(f.slip == Approx(u0).epsilon(1e-9));
  CHECK(f.amplitude == Approx(A).epsilon(1e-9));
  CHECK(f.surface_velocity == Approx(u0 + A).epsilon(1e-9));
  CHECK(f.residual_rms < 1e-9);
  CHECK(f.residual_max < 1e-9);
  // Too few points: nothing fitted.
  const BagnoldFit none = fit_bagnold_profile(z, u, z_base, H, 0.0195, 0.0225);
  CHECK(none.n_points == 3);
  CHECK(!none.converged);
  CHECK(bagnold_shape(z_base + 2 * H, z_base, H) == 1.0);
  // I = 3/2 A d / (sqrt(phi g cos theta) H^1.5).
  CHECK(bagnold_inertial_number(A, 5e-3, 0.57, 9.81, 0.4, H) ==
        Approx(1.5 * A * 5e-3 / (std::sqrt(0.57 * 9.81 * std::cos(0.4)) * std::pow(H, 1.5))).epsilon(1e-15));
}
