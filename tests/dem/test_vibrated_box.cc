// The side-wall vibrated box of thesis ch. 4 (dem/vibrated_box.h), the
// pair friction that makes its walls frictionless, the bed's mean-square
// displacement (its fluidization), and the intruder's virtual spring
// (dem/intruder_spring.h).
#include <granular/core/errors.h>
#include <granular/dem/bed.h>
#include <granular/dem/intruder_spring.h>
#include <granular/dem/vibrated_box.h>
#include <granular/dem/wall.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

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
                     DemSystemOptions{});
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

TEST_CASE("Bed MSD: horizontal and vertical, centre and near-wall ring, the intruder left out", "[dem][vibrated_box]")
{
  DemSystem sys = box_system(0.1, 1);
  sys.add_particle(0, 1e-3, Vector3(0.05, 0.05, 0.01));  // centre
  sys.add_particle(0, 1e-3, Vector3(0.005, 0.05, 0.01)); // within the 0.01 margin of the x = 0 wall
  sys.add_particle(0, 1e-3, Vector3(0.05, 0.05, 0.03));  // the intruder
  const BedDisplacement tracker(sys.particles(), 2, Vector3::Zero(), Vector3(0.1, 0.1, 0), 0.01);
  const BedDisplacement::Sample none = tracker.measure(sys.particles());
  CHECK(none.all.horizontal == 0.0);
  CHECK(none.all.count == 2);
  ParticleSet &p = sys.edit_particles();
  p.x[0] += Vector3(3e-3, 4e-3, 1e-3);  // Δx² + Δy² = 25e-6, Δz² = 1e-6
  p.x[1] += Vector3(-1e-3, 0, -2e-3);   // 1e-6, 4e-6
  p.x[2] += Vector3(0.01, 0.01, 0.01);  // not counted
  const BedDisplacement::Sample s = tracker.measure(sys.particles());
  CHECK(s.centre.count == 1);
  CHECK(s.wall.count == 1);
  CHECK(s.centre.horizontal == Approx(25e-6));
  CHECK(s.centre.vertical == Approx(1e-6));
  CHECK(s.wall.horizontal == Approx(1e-6));
  CHECK(s.wall.vertical == Approx(4e-6));
  CHECK(s.centre.rise == Approx(1e-3));
  CHECK(s.wall.rise == Approx(-2e-3));
  CHECK(s.all.rise == Approx(-0.5e-3));
  CHECK(s.all.horizontal == Approx(13e-6));
  CHECK(s.all.vertical == Approx(2.5e-6));
}

namespace
{
  /// The horizontal MSD [d²] of a 4 d x 4 d box of ~80 spheres of 3.5 mm
  /// (the scene's material), frictionless walls vibrated at Gamma with
  /// A, after `settle` s, at `times` [s] after that.
  std::vector<double> bed_msd(double A, double gamma, double settle, const std::vector<double> &times)
  {
    const double d = 3.5e-3, L = 4 * d, H = 4 * d;
    Domain       dom;
    dom.lo = Vector3(-A - d, -A - d, -d);
    dom.hi = Vector3(L + A + d, L + A + d, 12 * H);
    Material mat;
    mat.density = 2240, mat.restitution = 0.88, mat.friction = 0.5;
    SpringCoefficients c;
    c.k_n = 1e4, c.k_t = 2.0 / 7.0 * c.k_n;
    DemSystemOptions set;
    set.time_step_fraction = 0.1, set.skin = 7e-4;
    DemSystem sys(dom, {mat, mat}, c, {"hooke", "restitution", "linear_history", "coulomb"}, set);
    add_side_vibrated_box(sys, Vector3::Zero(), Vector3(L, L, H), {A, SideVibration::frequency_for(A, gamma, 9.81)}, 1);
    sys.add_wall(box_face_wall(2, 1, Vector3::Zero(), Vector3(L, L, 10 * H), 1));
    sys.set_pair_friction(0, 1, 0.0);
    std::mt19937_64 rng(3);
    LayeredBed      bed;
    bed.lo = Vector3(A, A, 0), bed.hi = Vector3(L - A, L - A, H), bed.speed = 0.01;
    bed.layers = {BedLayer{0, SpeciesSize{d, 0.1}, layer_count(0.6, L * L, H, SpeciesSize{d, 0.1}, 3)}};
    insert_layered_bed(sys, bed, rng);
    const double dt = sys.time_step();
    sys.run(std::size_t(settle / dt));
    const BedDisplacement tracker(sys.particles(), sys.particles().size(), Vector3::Zero(), Vector3(L, L, 0), d);
    std::vector<double> msd;
    double              t = 0;
    for (const double t_k : times)
      {
        sys.run(std::size_t((t_k - t) / dt)), t = t_k;
        msd.push_back(tracker.measure(sys.particles()).all.horizontal / (d * d));
      }
    return msd;
  }
} // namespace

TEST_CASE("Bed MSD: a bed the walls shake at Gamma = 20 diffuses, one whose walls stand still does not",
          "[dem][vibrated_box]")
{
  // A = 0.2 mm (2A/L = 2.9 %, a dense bed; at A = 1 mm the ~80 spheres are
  // a gas with an MSD of 2.6 d^2 after 0.02 s, the box's size). Measured
  // (seed 3, 0.3 s after the fall): 0.50 d^2 after 0.05 s, 1.84 after
  // 0.2 s, growing about linearly to 2.6 at 0.3 s, where the 4 d box caps
  // it. The still box has A = 0.1 um (Gamma = 2e-3, f = 70 Hz) and
  // 0.5 s to settle: 4e-7 and 6e-6 d^2, its contacts' last ringing.
  const std::vector<double> shaken = bed_msd(2e-4, 20, 0.3, {0.05, 0.2});
  const std::vector<double> still  = bed_msd(1e-7, 2e-3, 0.5, {0.05, 0.2});
  INFO("shaken " << shaken[0] << ", " << shaken[1] << "; still " << still[0] << ", " << still[1] << " d^2");
  CHECK(shaken[1] > 2 * shaken[0]); // grows with time
  CHECK(shaken[1] > 1.0);           // past a diameter rms: fluidized
  CHECK(still[1] < 1e-3);
}
