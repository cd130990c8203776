// Moving and vibrated plane walls: the wall velocity enters the contact law.
#include "dem_test_setup.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::dem;

TEST_CASE("A belt wall drags a resting sphere at mu g until it co-moves", "[dem][walls]")
{
  // Rotation off: Coulomb sliding gives v(t) = μ g t until v = u at t* = u/(μ g).
  const double g = 9.81, mu = 0.4, u = 0.1, r = 2.5e-3, k_n = 1e5;
  Domain       d;
  d.lo       = Vector3(0, 0, -0.01);
  d.hi       = Vector3(0.1, 0.1, 0.1);
  d.periodic = {{true, true, false}};
  Material mat;
  mat.friction = mu;
  SpringCoefficients s;
  s.k_n     = k_n;
  s.k_t     = 2.0 / 7.0 * k_n;
  s.gamma_t = std::sqrt(s.k_t); // critical damping: no stick-slip ringing at the end
  DemSystemOptions set;
  set.rotation = false;
  DemSystem sys(d, {mat}, s, {"hooke", "restitution", "linear_history", "coulomb"}, set);
  PlaneWall belt;
  belt.motion   = PlaneWall::Motion::constant_velocity;
  belt.velocity = Vector3(u, 0, 0); // slides in its own plane
  sys.add_wall(belt);
  const double m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  sys.add_particle(0, r, Vector3(0.05, 0.05, r - m * g / k_n));
  const double t_star = u / (mu * g);
  while (sys.time() < 0.5 * t_star)
    sys.step();
  const double v_half = sys.particles().v[0].x();
  // The first ~0.1 ms builds up the tangential spring (k_t, critically damped):
  // a lag of order sqrt(m/k_t) ~ 1e-4 s out of t*/2 = 13 ms, i.e. < 2 %.
  CHECK(v_half == Approx(mu * g * sys.time()).epsilon(0.02));
  while (sys.time() < 2.0 * t_star)
    sys.step();
  CHECK(sys.particles().v[0].x() == Approx(u).epsilon(1e-4));
}

TEST_CASE("A vibrated wall moves as A sin(2 pi f t) with the matching velocity", "[dem][walls]")
{
  PlaneWall w;
  w.motion    = PlaneWall::Motion::vibrated;
  w.amplitude = 2e-3;
  w.frequency = 25;
  const double t = 0.013, h = 1e-7;
  CHECK(w.displacement(t).z() == Approx(2e-3 * std::sin(2 * M_PI * 25 * t)).epsilon(1e-14));
  // Central difference of the displacement: error ~ h² ω³ A / 6, far below 1e-8 relative.
  const double fd = (w.displacement(t + h).z() - w.displacement(t - h).z()) / (2 * h);
  CHECK(w.wall_velocity(t).z() == Approx(fd).epsilon(1e-6));
  // A sphere on a floor vibrated at Γ = A ω² / g = 0.5 < 1 never takes off:
  // it rides the floor (started with the floor's velocity, so no impact).
  w.amplitude = 2e-4;
  Domain d;
  d.lo       = Vector3(0, 0, -0.01);
  d.hi       = Vector3(0.02, 0.02, 0.05);
  d.periodic = {{true, true, false}};
  DemSystem sys(d, {Material{}}, SpringCoefficients{}, {}, DemSystemOptions{});
  sys.add_wall(w);
  sys.add_particle(0, 2.5e-3, Vector3(0.01, 0.01, 2.5e-3), w.wall_velocity(0.0));
  double worst = 0;
  while (sys.time() < 0.08) // two periods
    {
      sys.step();
      worst = std::max(worst, std::abs(sys.particles().x[0].z() - 2.5e-3 -
                                       w.displacement(sys.time()).z()));
    }
  // Hertz overlap under at most 1.5 m g is ~1 µm (E = 5e7 Pa): stays within 3 µm of riding.
  CHECK(worst < 3e-6);
}

TEST_CASE("Tangential history survives neighbour-list rebuilds", "[dem][history]")
{
  // A non-rotating sphere resting on a glued sphere, 10° off the top
  // (tan 10° = 0.18 < μ = 0.5): only the tangential spring holds it. A third
  // sphere flying past forces a rebuild every few steps; a history lost at a
  // rebuild would let the sphere slip by ~ξ_eq each time.
  const double r = 2.5e-3, phi = 10.0 * M_PI / 180.0;
  Domain       d;
  d.lo       = Vector3(-0.05, -0.05, -0.05);
  d.hi       = Vector3(0.05, 0.05, 0.05);
  d.periodic = {{true, false, false}};
  SpringCoefficients s;
  s.k_n     = 1e5;
  s.k_t     = 2.0 / 7.0 * s.k_n;
  s.gamma_t = std::sqrt(s.k_t);
  DemSystemOptions set;
  set.rotation = false;
  DemSystem sys(d, {Material{}}, s, {"hooke", "restitution", "linear_history", "coulomb"}, set);
  sys.add_fixed_particle(0, r, Vector3::Zero());
  const Vector3 top = (2 * r - 1.6e-8) * Vector3(std::sin(phi), 0, std::cos(phi));
  sys.add_particle(0, r, top);
  sys.add_particle(0, r, Vector3(0, 0.03, 0), Vector3(5.0, 0, 0)); // periodic in x: forever
  const std::size_t builds0 = sys.n_neighbor_builds();
  double            drift   = 0;
  for (int k = 0; k < 40000; ++k)
    {
      sys.step();
      if (k > 2000) // after the spring has loaded (critically damped, ~1 ms)
        drift = std::max(drift, (sys.particles().x[1] - top).norm());
    }
  INFO(sys.n_neighbor_builds() - builds0 << " rebuilds, max displacement " << drift << " m");
  CHECK(sys.n_neighbor_builds() - builds0 > 100);
  // Static displacement: normal ~m g/k_n, tangential ~m g sinφ/k_t (< 0.2 µm);
  // one slip per rebuild would add > 100 of those.
  CHECK(drift < 1e-6);
}
