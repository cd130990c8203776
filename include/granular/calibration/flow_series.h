#ifndef granular_calibration_flow_series_h
#define granular_calibration_flow_series_h

/**
 * @file
 * The series a DEM flow is run to steady state on: its mean velocity U(t)
 * and kinetic energy KE(t) (dem::mean_flow_state), steady when the
 * detector of steady_state.h accepts both.
 */

#include <granular/calibration/steady_state.h>

#include <vector>

namespace granular::calibration
{
  struct FlowSeries
  {
    std::vector<double> time, mean_velocity, kinetic_energy; ///< [s], [m/s], [m²/s²]
    SteadyState         velocity, energy;                    ///< of the last is_steady()

    void add(double t, double U, double ke);
    /// Runs the detector on both series (default options); true if both are steady.
    bool is_steady();
    /// [s] where both are steady: the later of the two starts.
    double steady_start() const;
  };
} // namespace granular::calibration

#endif
