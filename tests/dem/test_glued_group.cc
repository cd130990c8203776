// Rigid groups of glued particles (moving rough walls) and the load servo
// that drives a shear cell's top wall (docs/theory/dem.md §9).
#include <granular/core/errors.h>
#include <granular/dem/servo.h>
#include <granular/dem/system.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular;
using namespace granular::dem;

namespace
{
  Domain periodic_xy_box(double L)
  {
    Domain d;
    d.lo       = Vector3(0, 0, -L);
    d.hi       = Vector3(L, L, L);
    d.periodic = {{true, true, false}};
    return d;
  }
} // namespace

TEST_CASE("A glued group moves rigidly at its velocity and carries a frictional sphere",
          "[dem][glued]")
{
  // Four glued spheres on a 2x2 square, moving at u along x through a
  // periodic box; a sphere rests in the hollow between them under gravity,
  // launched at the same speed. The group keeps its shape to round-off, the
  // list is rebuilt as it moves, and the sphere rides along at rest relative
  // to the group: the contacts see the members' velocity (if they saw a
  // glued particle at rest, the tangential springs would brake the sphere).
  const double r = 2.5e-3, L = 0.02, u = 0.5;
  SpringCoefficients s;
  s.k_n = 1e5;
  s.k_t = 2.0 / 7.0 * s.k_n;
  DemSystem sys(periodic_xy_box(L), {Material{}}, s,
                {"hooke", "restitution", "linear_history", "coulomb"});
  std::vector<std::size_t> members;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      members.push_back(sys.add_fixed_particle(0, r, Vector3(0.005 + 2 * r * a, 0.005 + 2 * r * b, 0)));
  const std::size_t g = sys.add_glued_group(members);
  // Resting in the hollow: centre at height sqrt(4r² − 2r²) = sqrt(2) r.
  const std::size_t ball = sys.add_particle(0, r, Vector3(0.005 + r, 0.005 + r, std::sqrt(2.0) * r + 1e-6),
                                          Vector3(u, 0, 0));
  sys.set_group_velocity(g, Vector3(u, 0, 0));
  const std::vector<Vector3> x0{sys.particles().x[0], sys.particles().x[1], sys.particles().x[2],
                                sys.particles().x[3]};
  const std::size_t builds0 = sys.n_neighbor_builds();
  const int         n       = 40000;
  sys.run(n);
  const double t = sys.time();
  for (std::size_t k = 0; k < 4; ++k)
    {
      Vector3 expect = x0[k] + Vector3(u * t, 0, 0);
      sys.domain().wrap(expect);
      const Vector3 dx = sys.domain().minimum_image(sys.particles().x[k] - expect);
      CHECK(dx.norm() < 1e-12);
      CHECK(sys.particles().v[k] == Vector3(u, 0, 0));
    }
  CHECK(sys.n_neighbor_builds() - builds0 > 20);
  // Carried along: the ball stays in the hollow (relative drift < 1 µm over 5 cm).
  const Vector3 rel =
    sys.domain().minimum_image(sys.particles().x[ball] - sys.particles().x[0]);
  INFO("ball relative to member 0: " << rel.transpose() << " after travel " << u * t << " m");
  CHECK(std::abs(rel.x() - r) < 1e-6);
  CHECK(std::abs(sys.particles().v[ball].x() - u) < 1e-3 * u);
  // The ball presses on the group with its weight: group force = -m g along z (static, 1e-6).
  const double m = sys.particles().mass[ball];
  CHECK(sys.group_force(g).z() == Approx(-m * 9.81).epsilon(1e-6));
}

TEST_CASE("The load servo holds a glued plate at the target force", "[dem][glued][servo]")
{
  // A column: glued sphere, mobile sphere, glued top sphere driven by the
  // servo with F_target = 1 N. Hooke contacts: at rest each overlap is
  // F/k_n, so the top sits at 4r − 2F/k_n, and the force it feels is F.
  const double r = 2.5e-3, F = 1.0;
  SpringCoefficients s;
  s.k_n = 1e5;
  DemSystemOptions set;
  set.gravity  = Vector3::Zero();
  set.rotation = false;
  DemSystem sys(periodic_xy_box(0.02), {Material{}}, s, {"hooke", "restitution", "none", "coulomb"}, set);
  sys.add_fixed_particle(0, r, Vector3(0.01, 0.01, 0));
  sys.add_particle(0, r, Vector3(0.01, 0.01, 2 * r + 2e-5));
  const std::size_t top = sys.add_fixed_particle(0, r, Vector3(0.01, 0.01, 4 * r + 1e-4));
  const std::size_t g   = sys.add_glued_group({top});
  const double      M   = 10.0 * sys.particles().mass[1];
  LoadServo servo({F, M, servo_damping(0.5 * s.k_n, M, 1.0)});

  REQUIRE_THROWS_AS(LoadServo({F, 0.0, 1.0}), InputError);
  REQUIRE_THROWS_AS(sys.add_glued_group({1}), InputError);   // mobile particle
  REQUIRE_THROWS_AS(sys.add_glued_group({top}), InputError); // already grouped

  double f_mean = 0.0;
  int    n_mean = 0;
  for (int k = 0; k < 40000; ++k)
    {
      sys.step();
      // The wall is pushed outwards (+z) by the contact force; the servo
      // velocity is outwards positive, the wall moves along +z with it.
      const double f = sys.group_force(g).z();
      sys.set_group_velocity(g, Vector3(0, 0, servo.update(f, sys.time_step())));
      if (k >= 30000)
        {
          f_mean += f;
          ++n_mean;
        }
    }
  f_mean /= n_mean;
  const double z_top = sys.particles().x[top].z();
  INFO("mean force " << f_mean << " N, top at " << z_top << " m, v = " << servo.velocity());
  CHECK(f_mean == Approx(F).epsilon(1e-6));
  CHECK(z_top == Approx(4 * r - 2 * F / s.k_n).epsilon(1e-7));
  CHECK(std::abs(servo.velocity()) < 1e-8);
  // The mobile sphere is squeezed symmetrically; the two walls carry ±F.
  CHECK(sys.particles().x[1].z() == Approx(2 * r - F / s.k_n).epsilon(1e-7));
}

TEST_CASE("LoadServo integrates the damped wall equation", "[dem][servo]")
{
  // Against a linear spring F = K (z0 − z): the servo wall is a damped
  // oscillator about z* = z0 − F_t/K; with ζ = 1 it settles monotonically
  // after the first approach (no overshoot beyond 1 % of the travel).
  const double K = 1e4, M = 0.01, Ft = 2.0, z0 = 0.0, dt = 1e-6;
  LoadServo    servo({Ft, M, servo_damping(K, M, 1.0)});
  double       z = z0, z_min = z0;
  for (int k = 0; k < 200000; ++k)
    {
      z += dt * servo.update(K * (z0 - z), dt);
      z_min = std::min(z_min, z);
    }
  const double z_star = z0 - Ft / K;
  CHECK(z == Approx(z_star).epsilon(1e-9));
  CHECK(z_min > z_star - 0.01 * Ft / K);
}
