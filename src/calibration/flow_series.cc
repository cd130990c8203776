#include <granular/calibration/flow_series.h>

#include <algorithm>

namespace granular::calibration
{
  void FlowSeries::add(double t, double U, double ke)
  {
    time.push_back(t);
    mean_velocity.push_back(U);
    kinetic_energy.push_back(ke);
  }

  bool FlowSeries::is_steady()
  {
    velocity = detect_steady_state(time, mean_velocity);
    energy   = detect_steady_state(time, kinetic_energy);
    return velocity.steady && energy.steady;
  }

  double FlowSeries::steady_start() const { return std::max(velocity.start_time, energy.start_time); }
} // namespace granular::calibration
