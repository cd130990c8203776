#ifndef granular_segregation_bed_mobility_h
#define granular_segregation_bed_mobility_h

/**
 * @file
 * The reductions of a vibrated bed's time series that say whether it is
 * fluidized, convects or compacts (docs/theory/segregation.md, "Is the bed
 * fluidized, does it convect, does it compact?"): the bed's mean height
 * without its intruder, a series' mean over its last vibration period (so
 * that the walls' periodic push averages out), the horizontal diffusion
 * coefficient from the slope of a mean-square displacement, and a series'
 * drift between its first and last batch.
 */

#include <granular/dem/particles.h>

#include <cstddef>
#include <vector>

namespace granular::segregation
{
  /// Mean height [m] of the particles' centres but `excluded` (p.size(): none).
  double mean_height_without(const dem::ParticleSet &particles, std::size_t excluded);

  /// Mean of the last n (≥ 1, ≤ x.size()) values.
  double mean_of_last(const std::vector<double> &x, std::size_t n);

  /// D_h [msd unit / time unit] from ⟨Δx² + Δy²⟩ = 4 D_h t: a quarter of the
  /// slope of the least-squares line through the second half of (t, msd),
  /// where the early cage and the start-up are over.
  double horizontal_diffusion(const std::vector<double> &t, const std::vector<double> &msd);

  /// The last batch mean of y less the first, y cut into `batches` batch
  /// means (calibration::batch_means).
  double batch_drift(const std::vector<double> &y, std::size_t batches);
} // namespace granular::segregation

#endif
