// The side-wall vibrated box of thesis ch. 4 (dem/vibrated_box.h), the
// pair friction that makes its walls frictionless, and the intruder's
// virtual spring (dem/intruder_spring.h).
#include <granular/core/errors.h>
#include <granular/dem/intruder_spring.h>
#include <granular/dem/vibrated_box.h>
#include <granular/dem/wall.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace granular::dem;

namespace
{
  DemSystem box_system(double L, int n_species, double friction = 0.4)
  {
    Domain d;
    d.lo = Vector3(-0.01, -0.01, -0.01);
    d.hi = Vector3(L + 0.01, L + 0.01, 0.1);
    Material mat;
    mat.friction = friction;
    SpringCoefficients s;
    s.k_n = 1e5;
    s.k_t = 2.0 / 7.0 * s.k_n;
    return DemSystem(d, std::vector<Material>(n_species, mat), s, {"hooke", "restitution", "linear_history", "coulomb"},
                     DemSettings{});
  }
} // namespace

TEST_CASE("Side walls: opposite ones in antiphase, adjacent ones out of phase, the area constant to O(A^2)",
          "[dem][walls][vibrated_box]")
{
  const double L = 0.035, A = 1e-3, f = 44.6;
  DemSystem    sys   = box_system(L, 1);
  const auto   walls = add_side_vibrated_box(sys, Vector3::Zero(), Vector3(L, L, 0.04), {A, f}, 0);
  REQUIRE(walls.size() == 5); // floor and four sides, no lid
  for (const double phase : {0.0, 0.1, 0.25, 0.6, 0.75})
    {
      const double t = phase / f, s = std::sin(2 * M_PI * phase);
      const AxisBox b = wall_bounds(sys, t, Vector3::Zero(), Vector3(0, 0, 0.05));
      CHECK(b.lo.x() == Approx(A * s).margin(1e-15));
      CHECK(b.hi.x() == Approx(L - A * s).margin(1e-15));
      CHECK(b.lo.y() == Approx(-A * s).margin(1e-15));
      CHECK(b.hi.y() == Approx(L + A * s).margin(1e-15));
      CHECK(b.lo.z() == 0.0);
      CHECK(b.hi.z() == 0.05); // no lid: the caller's top
      CHECK((b.hi.x() - b.lo.x()) * (b.hi.y() - b.lo.y()) == Approx(L * L - 4 * A * A * s * s).epsilon(1e-12));
    }
  CHECK(SideVibration{A, SideVibration::frequency_for(A, 8.0, 9.81)}.peak_acceleration(9.81) == Approx(8.0).epsilon(1e-14));
  // The domain must hold the walls' stroke.
  DemSystem tight = box_system(L, 1);
  CHECK_THROWS_AS(add_side_vibrated_box(tight, Vector3(-0.0095, 0, 0), Vector3(L, L, 0.04), {A, f}, 0),
                  granular::InputError);
  CHECK_THROWS_AS(add_side_vibrated_box(tight, Vector3::Zero(), Vector3(L, L, 0.04), {0.0, f}, 0), granular::InputError);
}

TEST_CASE("Pair friction 0 lets a belt wall slide under a resting sphere", "[dem][walls][vibrated_box]")
{
  // The belt of test_walls.cc, the sphere free to spin: with the pair
  // friction 0.4 it slides until it rolls, at v = 2u/7 (a solid sphere,
  // reached at t = 2u/(7 mu g) = 7.3 ms); with 0 the belt does not drag it at all.
  for (const double mu : {0.4, 0.0})
    {
      DemSystem sys = box_system(0.1, 2);
      sys.set_pair_friction(0, 1, mu);
      CHECK(sys.pair(1, 0).friction == mu);
      CHECK(sys.pair(0, 0).friction == 0.4);
      PlaneWall belt;
      belt.species  = 1;
      belt.motion   = PlaneWall::Motion::constant_velocity;
      belt.velocity = Vector3(0.1, 0, 0);
      sys.add_wall(belt);
      const double r = 2.5e-3, m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
      sys.add_particle(0, r, Vector3(0.05, 0.05, r - m * 9.81 / 1e5));
      while (sys.time() < 0.01)
        sys.step();
      if (mu > 0)
        CHECK(sys.particles().v[0].x() == Approx(2.0 / 7.0 * 0.1).epsilon(0.02));
      else
        CHECK(sys.particles().v[0].x() == 0.0);
    }
  DemSystem sys = box_system(0.1, 2);
  CHECK_THROWS_AS(sys.set_pair_friction(0, 1, -0.1), granular::InputError);
  CHECK_THROWS_AS(sys.set_pair_friction(0, 2, 0.1), granular::InputError);
}

TEST_CASE("The intruder's spring pulls along the vertical or along every axis", "[dem][intruder]")
{
  IntruderSpring s;
  s.anchor    = Vector3(1, 2, 3);
  s.stiffness = 80;
  const Vector3 x(1.5, 1.0, 3.25);
  CHECK(s.force(x).isApprox(Vector3(0, 0, -20)));
  s.all_axes = true;
  CHECK(s.force(x).isApprox(Vector3(-40, 80, -20)));
  // Picking and growing: the sphere nearest the target, grown in stages.
  DemSystem sys = box_system(0.1, 2);
  sys.add_particle(0, 1e-3, Vector3(0.02, 0.02, 0.02));
  sys.add_particle(0, 1e-3, Vector3(0.05, 0.05, 0.05));
  double d = 0;
  CHECK(nearest_moving_particle(sys, Vector3(0.049, 0.05, 0.05), &d) == 1);
  CHECK(d == Approx(1e-3));
  int stages = 0;
  grow_particle(sys, 1, 1, 2e-3, 10, [&] { ++stages; });
  CHECK(stages == 10);
  CHECK(sys.particles().radius[1] == 2e-3);
  CHECK(sys.particles().species[1] == 1);
}
