#ifndef granular_analysis_interface_measures_h
#define granular_analysis_interface_measures_h

/**
 * @file
 * Figures of one interface sample besides its spectrum: the mean height,
 * the peak-to-peak height of the interface averaged over a window (a
 * particle interface's raw peak-to-peak is grain-scale noise, about a
 * diameter at rest, so the linear-regime cut of analyse_fingering sees it
 * averaged over half the shortest wavelength it resolves), and the
 * wavelength of the largest mode.
 */

#include <granular/analysis/interface.h>
#include <granular/analysis/spectrum.h>

namespace granular::analysis
{
  /// [m] Mean of z. Throws InputError for an empty profile.
  double mean_height(const InterfaceProfile &profile);

  /**
   * [m] Peak-to-peak height of the running mean of z: each z_i replaced
   * by the mean of the z_j with |x_j − x_i| ≤ `half_width` [m]. Throws
   * InputError for an empty profile or a half width < 0.
   */
  double smoothed_peak_to_peak(const InterfaceProfile &profile, double half_width);

  /// [m] 1/k of the mode of largest amplitude (the first of equal ones); 0 for an empty spectrum.
  double dominant_wavelength(const Spectrum &spectrum);
} // namespace granular::analysis

#endif
