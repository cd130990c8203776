// Extreme cases end with a NumericalFailure that names the particles, never
// with NaN positions; bad input is an InputError naming the entry.
#include "dem_test_setup.h"

#include <granular/core/errors.h>

#include <catch2/catch.hpp>

#include <string>

using namespace granular::dem;
using namespace granular::dem::testing;
using Catch::Matchers::Contains;

namespace
{
  bool all_finite(const ParticleSet &p)
  {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.omega[i].allFinite())
        return false;
    return true;
  }

  std::string failure_of(DemSystem &sys, int max_steps)
  {
    try
      {
        sys.run(max_steps);
      }
    catch (const granular::NumericalFailure &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST_CASE("Deep overlap with a huge time step is a NumericalFailure naming both particles", "[dem][failure]")
{
  const double r = 2.5e-3;
  DemSystem    sys(open_box(0.1), {Material{}}, SpringCoefficients{}, {}, quiet_settings(0.02));
  sys.add_particle(0, r, Vector3(0, 0, 0), Vector3::Zero(), Vector3::Zero(), 11);
  sys.add_particle(0, r, Vector3(0.8 * r, 0, 0), Vector3::Zero(), Vector3::Zero(), 42);
  sys.set_time_step(1e-3); // ~10 contact times per step
  const std::string what = failure_of(sys, 10);
  INFO(what);
  CHECK_THAT(what, Contains("overlap") && Contains("id 11") && Contains("id 42"));
  CHECK(all_finite(sys.particles()));
}

TEST_CASE("A moderate overlap blown up by a huge time step is caught before NaN", "[dem][failure]")
{
  const double r = 2.5e-3;
  SpringCoefficients s;
  s.k_n = 1e7; // stiffest case of the issue
  DemSystem sys(open_box(0.1), {Material{}}, s, lsd(), quiet_settings(0.02));
  sys.add_particle(0, r, Vector3(0, 0, 0));
  sys.add_particle(0, r, Vector3(1.9 * r, 0, 0)); // δ = 0.1 r: legal
  sys.set_time_step(1e-4);                         // 30 contact times
  const std::string what = failure_of(sys, 100);
  INFO(what);
  CHECK_THAT(what, Contains("too fast") && Contains("particle id 1") && Contains("particle id 2"));
  CHECK(all_finite(sys.particles()));
}

TEST_CASE("A particle launched too fast for the time step is reported", "[dem][failure]")
{
  DemSystem sys(open_box(1.0), {Material{}}, SpringCoefficients{}, {}, quiet_settings(0.02));
  sys.add_particle(0, 2.5e-3, Vector3::Zero(), Vector3(3e4, 0, 0), Vector3::Zero(), 7);
  const std::string what = failure_of(sys, 1);
  INFO(what);
  CHECK_THAT(what, Contains("too fast") && Contains("id 7"));
  CHECK(all_finite(sys.particles()));
}

TEST_CASE("A particle too fast after the opening kick is not moved by the failing step", "[dem][failure]")
{
  // The kick, the speed check and the drift are one pass: the offender keeps
  // its position (it must not be carried out of the box or past its
  // neighbours), a slow particle elsewhere in the box moves on.
  for (const unsigned threads : {1u, 2u})
    {
      DemSystemOptions set = quiet_settings(0.02);
      set.threads     = threads;
      DemSystem sys(open_box(1.0), {Material{}}, SpringCoefficients{}, {}, set);
      const Vector3 x_fast(-0.2, 0, 0), x_slow(0.2, 0, 0);
      sys.add_particle(0, 2.5e-3, x_fast, Vector3(3e4, 0, 0), Vector3::Zero(), 7);
      sys.add_particle(0, 2.5e-3, x_slow, Vector3(0.1, 0, 0), Vector3::Zero(), 8);
      const std::string what = failure_of(sys, 1);
      INFO(threads << " thread(s): " << what);
      CHECK_THAT(what, Contains("too fast") && Contains("id 7") && !Contains("id 8"));
      CHECK(sys.particles().x[0] == x_fast);
      CHECK(sys.particles().x[1].x() > x_slow.x());
      CHECK(all_finite(sys.particles()));
    }
}

TEST_CASE("A particle leaving a non-periodic box is reported and frozen", "[dem][failure]")
{
  DemSystem sys(open_box(0.02), {Material{}}, SpringCoefficients{}, {}, quiet_settings(0.02));
  sys.add_particle(0, 2.5e-3, Vector3(0.0, 0, 0), Vector3(1.0, 0, 0), Vector3::Zero(), 5);
  sys.add_particle(0, 2.5e-3, Vector3(0, 0.006, 0), Vector3::Zero(), Vector3::Zero(), 6);
  const double dt = sys.time_step();
  sys.run(std::size_t(0.02 / dt)); // 20 mm at 1 m/s: beyond x = +10 mm
  REQUIRE(sys.lost_particles().size() == 1);
  CHECK(sys.lost_particles()[0] == 5);
  CHECK(sys.particles().active[0] == 0);
  CHECK(sys.particles().active[1] == 1);
  // It left at the boundary, within one step of travel.
  CHECK(sys.particles().x[0].x() == Approx(0.01).margin(1.01 * dt));
}

TEST_CASE("Bad contact input is an InputError naming the entry and allowed values", "[dem][input]")
{
  CHECK_THROWS_WITH(ContactModel({"hertzian", "none", "none", "coulomb"}),
                    Contains("Normal model") && Contains("hertz/material"));
  Material bad;
  bad.restitution = 1.5;
  CHECK_THROWS_AS(DemSystem(open_box(0.1), {bad}, SpringCoefficients{}, {}), granular::InputError);
  Domain thin = open_box(0.1);
  thin.periodic[0] = true;
  thin.hi.x()      = thin.lo.x() + 0.01; // shorter than 2 (d + skin)
  DemSystem sys(thin, {Material{}}, SpringCoefficients{}, {}, quiet_settings(0.02));
  sys.add_particle(0, 2.5e-3, Vector3::Zero());
  CHECK_THROWS_WITH(sys.step(), Contains("periodic length"));
}
