#ifndef granular_analysis_interface_history_h
#define granular_analysis_interface_history_h

/**
 * @file
 * The spectra of an interface over a run, and from them the measured
 * dispersion relation n(k) and the fastest-growing wavenumber k_c, to set
 * against the stability module's prediction.
 */

#include <granular/analysis/growth_fit.h>
#include <granular/analysis/spectrum.h>

#include <cstddef>
#include <vector>

namespace granular::analysis
{
  class InterfaceHistory
  {
  public:
    /// Mode amplitudes below this fraction of the largest amplitude of the
    /// same spectrum are transform round-off, not signal: growth_rates()
    /// skips them like A ≤ 0 (round-off grows with the modes that carry the
    /// signal, and would otherwise pass for a growing mode).
    static constexpr double round_off_floor = 1e-10;

    /// Appends the spectrum at time t [s]. Throws InputError unless t is
    /// finite and later than the last time, and s has the k grid of the
    /// first spectrum (same size, same values to 1e-12 relative).
    void add(double t, const Spectrum &s);

    std::size_t                size() const { return times_.size(); }
    const std::vector<double> &times() const { return times_; }       ///< [s]
    const std::vector<double> &wavenumbers() const { return k_; }     ///< [1/m]

    /// A(k_mode, t) [m] at every time; InputError if mode is out of range.
    std::vector<double> amplitude_series(std::size_t mode) const;

    /**
     * fit_exponential_growth() of every mode with amplitude_limit =
     * amplitude_limit_factor / k (thesis: 0.4 λ), after the round-off floor.
     * A fit is then kept valid only if the mode is resolved: at the end of
     * its window (t_end) its amplitude is at least `resolved_factor` times
     * the median amplitude over all modes at that time. The median is the
     * broadband level of the spectrum; for a binned particle interface that
     * is extraction noise, which itself grows as the interface steepens
     * (docs/theory/analysis.md) and would otherwise pass for growth. When
     * every mode carries signal (a continuum run seeded with broadband
     * noise), modes that never rise above the median lose their fit; pass 0
     * to keep them.
     */
    std::vector<GrowthFit> growth_rates(double                  amplitude_limit_factor = 0.4,
                                        const GrowthFitOptions &options         = {},
                                        double                  resolved_factor = 10.0) const;

    /// Index of the largest growth_rate among the valid fits (k_c =
    /// wavenumbers()[index]). InputError if fits does not have one entry
    /// per mode; NumericalFailure if none is valid.
    std::size_t fastest_growing_mode(const std::vector<GrowthFit> &fits) const;

    /// Index of the largest amplitude at time index time_index (the first of
    /// equal ones); InputError if time_index is out of range.
    std::size_t dominant_mode(std::size_t time_index) const;

  private:
    std::vector<double>              times_;
    std::vector<double>              k_;
    std::vector<std::vector<double>> amplitudes_; ///< [time][mode]
  };
} // namespace granular::analysis

#endif
