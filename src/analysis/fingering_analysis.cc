// The measured dispersion relation of a fingering run: linear window, fits,
// k_c. One implementation for the continuum and the particle scenes.
#include <granular/analysis/argument_check.h>
#include <granular/analysis/fingering_analysis.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace granular::analysis
{
  double parabola_vertex(const double (&k)[3], const double (&n)[3])
  {
    const double denom = (k[0] - k[1]) * (k[0] - k[2]) * (k[1] - k[2]);
    const double a     = (k[2] * (n[1] - n[0]) + k[1] * (n[0] - n[2]) + k[0] * (n[2] - n[1])) / denom;
    const double b =
      (k[2] * k[2] * (n[0] - n[1]) + k[1] * k[1] * (n[2] - n[0]) + k[0] * k[0] * (n[1] - n[2])) / denom;
    if (!(a < 0)) // not a maximum: the middle point is the best estimate
      return k[1];
    return std::clamp(-b / (2 * a), k[0], k[2]);
  }

  namespace
  {
    void check_options(const FingeringFitParameters &o)
    {
      constexpr const char *where = "analyse_fingering";
      if (!std::isfinite(o.fit_start_time))
        reject_argument(where, "fit start time", o.fit_start_time, "(-inf, inf) s");
      if (!(o.linear_regime_limit >= 0) || !std::isfinite(o.linear_regime_limit))
        reject_argument(where, "linear regime limit", o.linear_regime_limit, "[0, inf)");
      if (!(o.minimum_wavelength >= 0) || !std::isfinite(o.minimum_wavelength))
        reject_argument(where, "minimum wavelength", o.minimum_wavelength, "[0, inf) m");
    }

    // k_c between the box modes: the vertex of n(k) through the fastest
    // mode and its neighbours, and its error from theirs (linearised).
    void interpolate_k_c(FingeringAnalysis &a)
    {
      const std::size_t m = a.mode_c;
      a.k_c_interpolated  = a.k[m];
      if (m == 0 || m + 1 >= a.k.size() || !a.fits[m - 1].valid || !a.fits[m + 1].valid)
        return;
      const double k[3] = {a.k[m - 1], a.k[m], a.k[m + 1]};
      double       n[3] = {a.fits[m - 1].growth_rate, a.fits[m].growth_rate, a.fits[m + 1].growth_rate};
      a.k_c_interpolated = parabola_vertex(k, n);
      double variance    = 0;
      for (int j = 0; j < 3; ++j)
        {
          const double e = a.fits[m - 1 + j].growth_rate_error;
          if (!(e > 0))
            continue;
          const double n_j = n[j];
          n[j] += e;
          const double shifted = parabola_vertex(k, n);
          n[j] = n_j;
          variance += (shifted - a.k_c_interpolated) * (shifted - a.k_c_interpolated);
        }
      a.k_c_interpolated_error = std::sqrt(variance);
    }
  } // namespace

  FingeringAnalysis analyse_fingering(const InterfaceHistory &history, const std::vector<double> &peak_to_peak,
                                      const FingeringFitParameters &options)
  {
    check_options(options);
    if (peak_to_peak.size() != history.size())
      reject_input("analyse_fingering", std::to_string(peak_to_peak.size()) +
                                          " peak-to-peak amplitudes for " + std::to_string(history.size()) +
                                          " spectra (one per spectrum needed)");
    FingeringAnalysis a;
    a.k = history.wavenumbers();
    const std::vector<double> &t = history.times();

    // The fitted samples: from the start time to the end of the linear regime.
    std::size_t first = 0;
    while (first < t.size() && t[first] < options.fit_start_time * (1 - 1e-12))
      ++first;
    a.first_sample   = first;
    std::size_t last = first; // one past the last fitted sample
    for (; last < t.size(); ++last)
      {
        const std::size_t dominant = history.dominant_mode(last);
        if (options.linear_regime_limit > 0 &&
            peak_to_peak[last] > options.linear_regime_limit / a.k[dominant])
          {
            a.linear_regime_cut = true;
            break;
          }
        a.dominant_k.push_back(a.k[dominant]);
      }
    if (last - first < options.fit.min_points)
      {
        a.fits.assign(a.k.size(), GrowthFit{});
        a.why_not = std::to_string(last - first) + " samples between the fit start time " +
                    std::to_string(options.fit_start_time) + " s and the end of the linear regime" +
                    (last < t.size() ? " at " + std::to_string(t[last]) + " s" : std::string()) +
                    "; at least " + std::to_string(options.fit.min_points) + " needed";
        return a;
      }
    a.fit_begin         = t[first];
    a.linear_regime_end = t[last - 1];

    InterfaceHistory window;
    std::vector<std::vector<double>> series(a.k.size());
    for (std::size_t m = 0; m < a.k.size(); ++m)
      series[m] = history.amplitude_series(m);
    for (std::size_t i = first; i < last; ++i)
      {
        Spectrum s;
        s.k = a.k;
        for (std::size_t m = 0; m < a.k.size(); ++m)
          s.amplitude.push_back(series[m][i]);
        window.add(t[i], s);
      }
    a.fits = window.growth_rates(options.amplitude_limit_factor, options.fit, options.resolved_factor);

    for (std::size_t m = 0; m < a.fits.size(); ++m)
      if (a.fits[m].valid && 1.0 / a.k[m] >= options.minimum_wavelength * (1 - 1e-12) &&
          (!a.growing || a.fits[m].growth_rate > a.fits[a.mode_c].growth_rate))
        a.mode_c = m, a.growing = true;
    if (a.growing)
      interpolate_k_c(a);
    return a;
  }
} // namespace granular::analysis
