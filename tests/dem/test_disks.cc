// True 2D disks (Dimension = 2, disks = true): m = ρ π r² t, I = m r²/2, in
// the plane z = 0. Head-on LSD collision against Eq. 2.4 and π/sqrt(ω0² − γ²)
// with the disk mass; rolling on an incline a = 2/3 g sinθ for tanθ < 3μ
// (solid disk), against 5/7 g sinθ for tanθ < 7μ/2 for 2D spheres.
#include "collision_probe.h"
#include "dem_test_setup.h"

#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::dem;
using namespace granular::dem::testing;

namespace
{
  constexpr double g = 9.81, r = 2.5e-3, rho = 2500, thickness = 5e-3;

  DemSystemOptions plane_settings(bool disks)
  {
    DemSystemOptions s;
    s.dimension      = 2;
    s.disks          = disks;
    s.disk_thickness = thickness;
    s.gravity        = Vector3::Zero();
    return s;
  }
} // namespace

TEST_CASE("Disks have the mass and inertia of a solid disk of thickness t", "[dem][2d][disks]")
{
  DemSystem sys(open_box(0.1), {Material{}}, SpringCoefficients{}, lsd(), plane_settings(true));
  sys.add_particle(0, r, Vector3::Zero());
  const double m = rho * M_PI * r * r * thickness;
  CHECK(sys.particles().mass[0] == Approx(m).epsilon(1e-15));
  CHECK(sys.particles().inertia(0) == Approx(0.5 * m * r * r).epsilon(1e-15));
  // Disks need the plane; a thickness must be positive.
  DemSystemOptions bad = plane_settings(true);
  bad.dimension   = 3;
  CHECK_THROWS_AS(DemSystem(open_box(0.1), {Material{}}, SpringCoefficients{}, lsd(), bad),
                  granular::InputError);
  bad                = plane_settings(true);
  bad.disk_thickness = 0;
  CHECK_THROWS_AS(DemSystem(open_box(0.1), {Material{}}, SpringCoefficients{}, lsd(), bad),
                  granular::InputError);
}

TEST_CASE("Two-disk LSD collision: restitution and contact time with the disk mass", "[dem][2d][disks]")
{
  for (const double e : {0.06, 0.5, 0.88, 0.98})
    {
      Material mat;
      mat.restitution = e;
      SpringCoefficients springs;
      springs.k_n = 1e4;
      DemSystemOptions set = plane_settings(true);
      set.time_step_fraction = 0.0025; // 400 steps per contact, as the sphere test
      DemSystem sys(open_box(0.1), {mat}, springs, lsd(), set);
      const double v = 0.5;
      // Oblique in the plane: the collision axis is (cos 30°, sin 30°, 0).
      const Vector3 n(std::cos(M_PI / 6), std::sin(M_PI / 6), 0);
      sys.add_particle(0, r, -(r + 1e-5) * n, 0.5 * v * n);
      sys.add_particle(0, r, (r + 1e-5) * n, -0.5 * v * n);
      const CollisionMeasurement res = measure_collision(sys, n, v);
      const double e_meas = res.restitution;
      const double m_eff  = 0.5 * rho * M_PI * r * r * thickness;
      const double omega0 = std::sqrt(springs.k_n / m_eff);
      const double gamma  = -restitution_beta(e) * omega0;
      const double t_c    = M_PI / std::sqrt(omega0 * omega0 - gamma * gamma);
      INFO("e = " << e << ": measured " << e_meas << ", t_c " << res.contact_time << " vs " << t_c);
      // Same half-step dashpot error as for spheres: measured |Δe| <= 1.5e-3
      // (e = 0.5), t_c within 8e-4; tolerances as the sphere test.
      CHECK(e_meas == Approx(e).margin(2e-3));
      CHECK(res.contact_time == Approx(t_c).epsilon(1e-2));
      CHECK(sys.particles().x[0].z() == 0.0);
    }
}

namespace
{
  /// Acceleration along the slope between t = 0.05 and 0.15 s of a particle
  /// on the wall y = 0 with gravity g (sinθ, −cosθ, 0) in the plane.
  double incline_2d(bool disks, double theta_deg, double mu)
  {
    const double theta = theta_deg * M_PI / 180.0;
    Domain       d;
    d.lo       = Vector3(0, -0.01, -0.01);
    d.hi       = Vector3(0.1, 0.1, 0.01);
    d.periodic = {{true, false, false}};
    Material mat;
    mat.restitution = 0.3;
    mat.friction    = mu;
    SpringCoefficients s;
    s.k_n     = 1e5;
    s.k_t     = 2.0 / 7.0 * s.k_n;
    s.gamma_t = std::sqrt(s.k_t); // critical tangential damping for m* = m (as the 3D test)
    DemSystemOptions set = plane_settings(disks);
    set.gravity     = g * Vector3(std::sin(theta), -std::cos(theta), 0);
    DemSystem sys(d, {mat}, s, {"hooke", "restitution", "linear_history", "coulomb"}, set);
    PlaneWall floor;
    floor.normal = Vector3::UnitY();
    sys.add_wall(floor);
    const double m = disks ? rho * M_PI * r * r * thickness : rho * 4.0 / 3.0 * M_PI * r * r * r;
    sys.add_particle(0, r, Vector3(0.05, r - m * g * std::cos(theta) / s.k_n, 0));
    double v1 = 0, t1 = 0;
    while (sys.time() < 0.15)
      {
        sys.step();
        if (t1 == 0 && sys.time() >= 0.05)
          {
            t1 = sys.time();
            v1 = sys.particles().v[0].x();
          }
      }
    CHECK(sys.particles().x[0].z() == 0.0);
    return (sys.particles().v[0].x() - v1) / (sys.time() - t1);
  }
} // namespace

TEST_CASE("Disk on an incline rolls at 2/3 g sin(theta) below tan(theta) = 3 mu", "[dem][2d][disks][incline]")
{
  struct Case
  {
    bool   disks;
    double theta, mu;
  };
  // θ = 58°, μ = 0.5: tanθ = 1.60 lies between 3μ = 1.5 (disk) and 7μ/2 = 1.75
  // (sphere): the disk slips where the sphere still rolls.
  const Case cases[] = {{true, 20, 0.5}, {true, 40, 0.5}, {true, 58, 0.5},
                        {false, 40, 0.5}, {false, 58, 0.5}, {true, 30, 0.0}};
  for (const auto &c : cases)
    {
      const double th      = c.theta * M_PI / 180.0;
      const double rolling_factor = c.disks ? 2.0 / 3.0 : 5.0 / 7.0;
      const double slip_limit     = c.disks ? 3.0 * c.mu : 3.5 * c.mu;
      const bool   rolling        = std::tan(th) < slip_limit;
      const double a_expected     = rolling ? rolling_factor * g * std::sin(th)
                                            : g * (std::sin(th) - c.mu * std::cos(th));
      const double a = incline_2d(c.disks, c.theta, c.mu);
      INFO((c.disks ? "disk" : "sphere") << ", theta " << c.theta << ", mu " << c.mu
                                         << (rolling ? " (rolls)" : " (slips)") << ": a = " << a
                                         << " vs " << a_expected << ", relative error "
                                         << a / a_expected - 1);
      // After the tangential transient (period 2π sqrt(m/k_t) ≈ 1 ms, critically
      // damped) the motion is exactly uniformly accelerated: measured
      // |error| <= 4.1e-12 relative (round-off); allow 1e-8 as the 3D test.
      CHECK(a == Approx(a_expected).epsilon(1e-8));
    }
}
