#include <granular/dem/time_step.h>

#include <granular/core/errors.h>
#include <granular/dem/system.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace granular::dem
{
  IntervalSteps time_step_fitting(const double time_step, const double interval)
  {
    if (!(time_step > 0.0) || !std::isfinite(time_step) || !(interval > 0.0) || !std::isfinite(interval))
      throw InternalError("dem::time_step_fitting: needs a finite time step and interval > 0, got " +
                          std::to_string(time_step) + " s and " + std::to_string(interval) + " s");
    IntervalSteps s;
    s.steps     = std::max<std::size_t>(1, std::size_t(std::ceil(interval / time_step)));
    s.time_step = interval / double(s.steps);
    return s;
  }

  std::size_t fit_time_step(DemSystem &system, const double interval)
  {
    const IntervalSteps s = time_step_fitting(system.time_step(), interval);
    system.set_time_step(s.time_step);
    return s.steps;
  }
} // namespace granular::dem
