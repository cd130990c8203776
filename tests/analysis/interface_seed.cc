// The seeding modes of an initial interface: the random modes' RMS and
// reproducibility, and the cosine modes of a sampled profile.
#include <granular/analysis/interface_seed.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace granular::analysis;

namespace
{
  /// RMS over [0, L] of Σ a_m cos(k m x + phase_m) (midpoint rule, 20000 points).
  double rms_of(const InterfaceModes &m, const double k)
  {
    const std::size_t n = 20000;
    double            s = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double x = (i + 0.5) / n; // L = 1
        double       z = 0;
        for (std::size_t j = 0; j < m.amplitude.size(); ++j)
          z += m.amplitude[j] * std::cos(k * (j + 1) * x + m.phase[j]);
        s += z * z / n;
      }
    return std::sqrt(s);
  }
} // namespace

TEST_CASE("random interface modes have the requested RMS and are reproducible")
{
  const InterfaceModes walls = random_interface_modes(24, 5e-4, false, false, 3);
  REQUIRE(walls.amplitude.size() == 24);
  for (const double p : walls.phase)
    CHECK(p == 0.0);
  // Cosines cos(π m x / L) are orthogonal on [0, L]: the RMS is exact up to
  // the quadrature (~1e-8 at 20000 points for 24 modes).
  CHECK(rms_of(walls, M_PI) == Approx(5e-4).epsilon(1e-6));

  const InterfaceModes periodic = random_interface_modes(24, 5e-4, false, true, 3);
  CHECK(rms_of(periodic, 2 * M_PI) == Approx(5e-4).epsilon(1e-6));
  CHECK(std::any_of(periodic.phase.begin(), periodic.phase.end(), [](double p) { return p > 0.5; }));

  // The same seed gives the same modes; another seed different ones.
  CHECK(random_interface_modes(24, 5e-4, false, false, 3).amplitude == walls.amplitude);
  CHECK(random_interface_modes(24, 5e-4, false, false, 4).amplitude != walls.amplitude);

  // Flat: the same |a_m| in every mode, so sqrt(24 a²/2) = RMS.
  const InterfaceModes flat = random_interface_modes(24, 5e-4, true, false, 3);
  for (const double a : flat.amplitude)
    CHECK(std::abs(a) == Approx(5e-4 / std::sqrt(12.0)).epsilon(1e-12));
}

TEST_CASE("profile cosine modes recover a sampled cosine, whatever the points' order")
{
  const double        L = 0.2, h = 0.1, a3 = 0.002;
  std::vector<double> x, z;
  for (int i = 0; i <= 400; ++i)
    {
      x.push_back(L * i / 400.0);
      z.push_back(h + a3 * std::cos(3 * M_PI * x.back() / L));
    }
  // Shuffled: the function sorts the points itself.
  std::vector<std::size_t> order(x.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937(1));
  std::vector<double> xs, zs;
  for (const auto i : order)
    xs.push_back(x[i]), zs.push_back(z[i]);

  const std::vector<double> a = profile_cosine_modes(xs, zs, L, 8);
  REQUIRE(a.size() == 8);
  // Linear interpolation between points 0.5 mm apart loses ~(k Δx)²/8 of
  // the amplitude (3e-5 here); the midpoint rule is exact for these modes.
  CHECK(a[2] == Approx(a3).epsilon(1e-4));
  for (std::size_t m = 0; m < a.size(); ++m)
    if (m != 2)
      CHECK(std::abs(a[m]) < 1e-6 * a3);
  CHECK(profile_cosine_modes({}, {}, L, 8).empty());
}
