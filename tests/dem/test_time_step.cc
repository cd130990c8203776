// A time step that fits an interval (time_step.h): whole steps, never
// longer than the system's own step, set in the system by the module.
#include "dem_test_setup.h"

#include <granular/core/errors.h>
#include <granular/dem/time_step.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace granular::dem;
using namespace granular::dem::testing;

TEST_CASE("time_step_fitting: ceil(interval / dt) steps of interval / n", "[dem][time_step]")
{
  // 1 s in steps of at most 0.3 s: 4 steps of 0.25 s.
  IntervalSteps s = time_step_fitting(0.3, 1.0);
  CHECK(s.steps == 4);
  CHECK(s.time_step == 0.25);
  // A step that already fits is kept: 0.1 s in steps of 0.025 s.
  s = time_step_fitting(0.025, 0.1);
  CHECK(s.steps == 4);
  CHECK(s.time_step == 0.025);
  // An interval shorter than the step: one step of the interval.
  s = time_step_fitting(1.0, 0.2);
  CHECK(s.steps == 1);
  CHECK(s.time_step == 0.2);
  // Never longer than the given step, and n steps fill the interval.
  for (const double dt : {1.234e-5, 3.3e-6, 7e-7})
    {
      s = time_step_fitting(dt, 0.1);
      CHECK(s.time_step <= dt);
      CHECK(double(s.steps) * s.time_step == Approx(0.1).epsilon(1e-14));
      CHECK(s.steps == std::size_t(std::ceil(0.1 / dt)));
    }
}

TEST_CASE("time_step_fitting refuses a step or interval that is not finite and > 0", "[dem][time_step]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad : {0.0, -1.0, nan, std::numeric_limits<double>::infinity()})
    {
      CHECK_THROWS_AS(time_step_fitting(bad, 0.1), granular::InternalError);
      CHECK_THROWS_AS(time_step_fitting(1e-4, bad), granular::InternalError);
    }
}

TEST_CASE("fit_time_step shortens the system's automatic step to fit the interval", "[dem][time_step]")
{
  DemSystem sys(open_box(0.1), {Material{}}, SpringCoefficients{}, {}, quiet_settings(0.02));
  sys.add_particle(0, 2.5e-3, Vector3::Zero());
  const double automatic = sys.time_step();
  const double interval  = 1000.5 * automatic;
  const std::size_t n    = fit_time_step(sys, interval);
  CHECK(n == 1001);
  CHECK(sys.time_step() == interval / 1001.0);
  CHECK(sys.time_step() < automatic);
  // The step is now fixed: a particle added later does not change it.
  sys.add_particle(0, 1e-3, Vector3(0.02, 0, 0));
  CHECK(sys.time_step() == interval / 1001.0);
}
