#ifndef granular_scenes_fingering_report_h
#define granular_scenes_fingering_report_h

// The report of a fingering run, the same for every scene that measures
// fingering (the continuum rayleigh_taylor and the particle dem_fingering):
// from the interface spectra sampled over the run, analysis::
// analyse_fingering() and then the summary keys (k_c_per_mm, lambda_c_mm,
// n_c_per_s, onset_time_s, Y_at_onset, fingering, ...), growth-rates.csv
// and the interface, amplitude and dispersion PNGs. One writer, so the key
// names and files of both scenes are the same.

#include <granular/analysis/fingering_analysis.h>
#include <granular/analysis/interface.h>
#include <granular/analysis/interface_history.h>
#include <granular/analysis/spectrum.h>
#include <granular/stability/yield_criterion.h>

#include <string>
#include <vector>

namespace granular
{
  class RunContext;

  /// What a scene recorded at its sample times (all of the same length).
  struct FingeringSamples
  {
    const std::vector<double>                    &times;    ///< [s]
    const std::vector<analysis::Spectrum>        &spectra;  ///< A(k, t)
    const std::vector<analysis::InterfaceProfile> &profiles; ///< z(x, t)
    const std::vector<double>                    &pressure; ///< [Pa] mean granular pressure on the interface
    const std::vector<double>                    &amplitude; ///< [m] max − min of z(x)
  };

  /// The linear theory for the same box, when the scene has one.
  struct FingeringTheory
  {
    bool                available = false;
    std::vector<double> k_per_m, n_per_s; ///< its box modes (k = 1/λ) and rates
  };

  struct FingeringReportOptions
  {
    /// Passed to analyse_fingering; minimum_wavelength already the scene's
    /// resolution limit (reported as minimum_wavelength_mm).
    analysis::FingeringFitParameters fit;
    /// [m] the wavelength a run was seeded with (0: none): its mode's fit is reported.
    double seeded_wavelength = 0;
    /// Y at onset (stability::yield_parameter): everything but λ_c, which
    /// is the measured one. Its g is the scene's driving gravity: the net
    /// weight difference the gas leaves, over the density contrast.
    stability::YieldInput yield;
    /// [m/s^2] The full gravity, for the *_full_contrast keys: Y with the
    /// whole contrast φ(ρ_H − ρ_L) g, the thesis' definition, which the DEM
    /// scene uses as its own Y. Both scenes write these keys, so that their
    /// Y compare like with like. 0: the same as yield.g.
    double full_gravity = 0;
    /// File names: <prefix>-interface.png, -amplitude.png, -dispersion.png.
    std::string plot_prefix;
    /// Interface snapshots in <prefix>-interface.png, evenly spaced in time.
    unsigned snapshots = 5;
  };

  struct FingeringReport
  {
    analysis::InterfaceHistory history;
    analysis::FingeringAnalysis analysis;
  };

  /**
   * Analyses the samples and writes the summary keys into ctx.summary();
   * on the root rank also growth-rates.csv (k, n, its error, valid, onset,
   * the theory's n) and the three PNGs. Returns the history and the
   * analysis for the scene's own log line and plots.
   */
  FingeringReport write_fingering_report(RunContext &ctx, const FingeringSamples &samples,
                                         const FingeringTheory &theory, const FingeringReportOptions &options);
} // namespace granular

#endif
