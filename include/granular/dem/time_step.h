#ifndef granular_dem_time_step_h
#define granular_dem_time_step_h

/**
 * @file
 * A DEM time step that fits an interval: a scene that samples every
 * `interval` seconds runs a whole number of steps between samples, so that
 * its samples land on multiples of the interval. The system's own step
 * (DEM/Time step, or the automatic fraction of the shortest contact time,
 * DemSystem::time_step) is shortened to fit, never lengthened: the module
 * owns the step, a scene asks for one that fits.
 */

#include <cstddef>

namespace granular::dem
{
  class DemSystem;

  /// A whole number of steps of one length that fill an interval.
  struct IntervalSteps
  {
    std::size_t steps     = 1;   ///< [-] steps per interval (at least 1)
    double      time_step = 0.0; ///< [s] interval / steps
  };

  /**
   * The longest step not above `time_step` [s] that divides `interval` [s]
   * into whole steps: n = max(1, ceil(interval / time_step)) steps of
   * interval / n. InternalError for a step or interval that is not finite
   * and > 0.
   */
  IntervalSteps time_step_fitting(double time_step, double interval);

  /// Sets the system's step to time_step_fitting(system.time_step(),
  /// interval).time_step and returns the steps per interval.
  std::size_t fit_time_step(DemSystem &system, double interval);
} // namespace granular::dem

#endif
