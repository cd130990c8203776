// The CG pressure gradient of Eq. 4.12's hydrostatic buoyancy, on a lattice
// column whose contacts carry exactly the weight above them.
#include <granular/core/errors.h>
#include <granular/segregation/bed_pressure_gradient.h>
#include <granular/segregation/buoyancy.h>

#include <catch2/catch.hpp>

using namespace granular::segregation;
using granular::InputError;

namespace
{
  constexpr double a = 2e-3, m = 1e-5, g = 9.81; // lattice spacing [m], mass [kg]
  constexpr int    n = 3, N = 16;                // columns per side, layers

  /**
   * A simple cubic lattice of n x n columns of N particles at rest on a
   * floor, each vertical contact carrying the weight of the particles above
   * it (the floor's the whole column's) and no other contact: σ_zz steps
   * down by m g / a² a layer, σ_xx = σ_yy = 0, so the horizontally averaged
   * P = σ_zz / 3 falls as ρ g / 3 with ρ = m / a³, and the line through the
   * steps' midpoints is P(z) = ρ g (N a − z) / 3.
   */
  granular::cg::Snapshot column()
  {
    granular::cg::Snapshot s;
    s.box.hi = Eigen::Vector3d(n * a, n * a, 2 * N * a);
    long id  = 1;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < N; ++k, ++id)
          {
            const Eigen::Vector3d x((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
            s.particles.push_back({id, 1, x, Eigen::Vector3d::Zero(), 0.5 * a, m});
            const double above = double(N - 1 - k) * m * g;
            if (k + 1 < N) // the one above pushes this one down
              s.contacts.push_back({id, id + 1, Eigen::Vector3d(0, 0, -above), x, Eigen::Vector3d(0, 0, a)});
            if (k == 0) // the floor holds the column
              s.contacts.push_back({id, -1, Eigen::Vector3d(0, 0, N * m * g), x, Eigen::Vector3d(0, 0, -0.5 * a)});
          }
    return s;
  }

  BedPressureGradientOptions band(double lower, double upper)
  {
    return {0.5 * a, lower, upper, 0.25 * a};
  }
} // namespace

TEST_CASE("The CG pressure gradient of a lattice column is its hydrostatic rho g / 3")
{
  const double rho = m / (a * a * a), expected = -rho * g / 3.0;
  // Bands over whole layers, away from the floor and the top, where the
  // Gaussian (sd a/2) smooths the steps into the line: the ripple left is
  // exp(−π²/2) = 0.7 % of a step, and it cancels over whole periods.
  for (const auto &[lower, upper] : {std::pair{3 * a, 13 * a}, std::pair{5 * a, 9 * a}, std::pair{4.5 * a, 7.5 * a}})
    {
      const granular::analysis::LineFit fit = pressure_profile_fit(column(), band(lower, upper));
      CHECK(fit.slope == Approx(expected).epsilon(1e-3));
      // The line itself: P(z) = ρ g (N a − z) / 3, so its zero is at the column's top.
      CHECK(-fit.intercept / fit.slope == Approx(N * a).epsilon(1e-3));
    }
  // Eq. 4.12 with it: −(∂P/∂z) Ṽ for a cell twice the lattice's.
  const double V = 2 * a * a * a;
  CHECK(hydrostatic_buoyancy(pressure_profile_fit(column(), band(3 * a, 13 * a)).slope, V) ==
        Approx(rho * g * V / 3.0).epsilon(1e-3));
}

TEST_CASE("The pressure gradient's options out of range throw InputError naming them")
{
  CHECK_THROWS_WITH(pressure_profile_fit(column(), {0, a, 5 * a, 0.25 * a}), Catch::Contains("kernel width"));
  CHECK_THROWS_WITH(pressure_profile_fit(column(), {0.5 * a, 5 * a, 5 * a, 0.25 * a}), Catch::Contains("band"));
  CHECK_THROWS_WITH(pressure_profile_fit(column(), {0.5 * a, a, 5 * a, 0}), Catch::Contains("spacing"));
  CHECK_THROWS_WITH(pressure_profile_fit(column(), {0.5 * a, a, 2 * a, 2 * a}), Catch::Contains("spacing"));
  CHECK_THROWS_AS(pressure_profile_fit(column(), {0.5 * a, a, 5 * a, 0}), InputError);
}
