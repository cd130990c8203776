#ifndef granular_analysis_fingering_analysis_h
#define granular_analysis_fingering_analysis_h

/**
 * @file
 * The measured dispersion relation of a fingering run, the same for a
 * continuum and a particle interface: which samples are still linear, the
 * growth-rate fit of every mode over them, the fastest-growing mode k_c
 * (the discrete box mode and the vertex of n(k) through its neighbours)
 * and the dominant mode over time. docs/theory/analysis.md says why each
 * window is chosen.
 */

#include <granular/analysis/growth_fit.h>
#include <granular/analysis/interface_history.h>

#include <cstddef>
#include <string>
#include <vector>

namespace granular::analysis
{
  struct FingeringFitParameters
  {
    /// [s] samples before this time are not fitted (a start-up transient).
    double fit_start_time = 0;
    /// Per mode: a sample is fitted while A(k) < factor / k (thesis: 0.4 λ).
    double amplitude_limit_factor = 0.4;
    /**
     * Whole interface: the linear regime ends at the first sample where the
     * peak-to-peak amplitude of the interface exceeds this fraction of the
     * dominant mode's wavelength; no mode is fitted beyond it. 0 switches
     * the cut off. With many modes of similar size the interface leaves the
     * linear regime long before any single mode reaches 0.4 λ.
     */
    double linear_regime_limit = 0.15;
    /// [m] modes of shorter wavelength are fitted but not candidates for k_c
    /// (under-resolved on the mesh or the particle grid).
    double minimum_wavelength = 0;
    GrowthFitOptions fit;
    /// See InterfaceHistory::growth_rates.
    double resolved_factor = 10;
  };

  struct FingeringAnalysis
  {
    std::vector<double>    k;    ///< [1/m] the modes (k = 1/λ)
    std::vector<GrowthFit> fits; ///< one per mode
    double      fit_begin = 0;   ///< [s] first fitted sample
    std::size_t first_sample = 0; ///< index of the first sample at or after the fit start time (dominant_k[0]'s)
    double      linear_regime_end = 0; ///< [s] last fitted sample
    bool        linear_regime_cut = false; ///< the interface left the linear regime in the record
    bool        growing = false; ///< some mode at λ ≥ minimum has a valid fit
    std::size_t mode_c  = 0;     ///< the fastest of those
    /// [1/m] vertex of the parabola through n at mode_c and its two
    /// neighbours when both have valid fits (else k[mode_c]), clipped to
    /// the neighbours' span; its standard error from the three rates' errors.
    double      k_c_interpolated = 0, k_c_interpolated_error = 0;
    /// [1/m] the mode of largest amplitude at every sample up to the end
    /// of the linear regime.
    std::vector<double> dominant_k;
    /// Empty, or why nothing could be fitted (too few samples in the
    /// window); the fits are then all invalid.
    std::string why_not;
  };

  /**
   * Analyses the history of an interface. peak_to_peak [m] holds the
   * interface's max − min height at every time of history (same length).
   * Throws InputError for a length mismatch or options out of range. Fewer
   * than options.fit.min_points samples in the window is a result, not an
   * error: why_not says so and no fit is valid.
   */
  FingeringAnalysis analyse_fingering(const InterfaceHistory &history, const std::vector<double> &peak_to_peak,
                                      const FingeringFitParameters &options);

  /// Vertex of the parabola through (k_i, n_i), i = 0, 1, 2 (k increasing,
  /// n_1 the largest), clipped to [k_0, k_2].
  double parabola_vertex(const double (&k)[3], const double (&n)[3]);
} // namespace granular::analysis

#endif
