// Spectra over time and the measured dispersion relation n(k), k_c.
#include <granular/analysis/argument_check.h>
#include <granular/analysis/interface_history.h>
#include <granular/core/errors.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace granular::analysis
{
  void InterfaceHistory::add(double t, const Spectrum &s)
  {
    constexpr const char *where = "InterfaceHistory::add";
    if (!std::isfinite(t))
      reject_argument(where, "time", t, "(-inf, inf) s");
    if (!times_.empty() && !(t > times_.back()))
      reject_argument(where, "time", t,
                      ("(" + std::to_string(times_.back()) + ", inf) s (after the last one)").c_str());
    if (s.k.size() != s.amplitude.size() || s.k.empty())
      reject_input(where, "spectrum with " + std::to_string(s.k.size()) + " wavenumbers and " +
                            std::to_string(s.amplitude.size()) + " amplitudes");
    for (double k : s.k)
      if (!(k > 0) || !std::isfinite(k))
        reject_argument(where, "wavenumber", k, "(0, inf) 1/m");
    if (times_.empty())
      k_ = s.k;
    else
      {
        if (s.k.size() != k_.size())
          reject_argument(where, "number of modes", static_cast<double>(s.k.size()),
                          ("[" + std::to_string(k_.size()) + ", " + std::to_string(k_.size()) +
                           "] (that of the first spectrum)")
                            .c_str());
        for (std::size_t m = 0; m < k_.size(); ++m)
          if (std::abs(s.k[m] - k_[m]) > 1e-12 * std::abs(k_[m]))
            reject_argument(where, "wavenumber " + std::to_string(m), s.k[m],
                            ("[" + std::to_string(k_[m]) + "] 1/m (that of the first spectrum)")
                              .c_str());
      }
    times_.push_back(t);
    amplitudes_.push_back(s.amplitude);
  }

  std::vector<double> InterfaceHistory::amplitude_series(std::size_t mode) const
  {
    if (mode >= k_.size())
      reject_argument("InterfaceHistory::amplitude_series", "mode", static_cast<double>(mode),
                      ("[0, " + std::to_string(k_.size()) + ")").c_str());
    std::vector<double> a(times_.size());
    for (std::size_t i = 0; i < times_.size(); ++i)
      a[i] = amplitudes_[i][mode];
    return a;
  }

  std::vector<GrowthFit> InterfaceHistory::growth_rates(double                  amplitude_limit_factor,
                                                        const GrowthFitOptions &options,
                                                        double                  resolved_factor) const
  {
    constexpr const char *where = "InterfaceHistory::growth_rates";
    if (!(amplitude_limit_factor > 0) || !std::isfinite(amplitude_limit_factor))
      reject_argument(where, "amplitude limit factor", amplitude_limit_factor, "(0, inf)");
    if (!(resolved_factor >= 0) || !std::isfinite(resolved_factor))
      reject_argument(where, "resolved factor", resolved_factor, "[0, inf)");
    std::vector<double> floor(times_.size()), median(times_.size());
    for (std::size_t i = 0; i < times_.size(); ++i)
      {
        std::vector<double> a = amplitudes_[i];
        floor[i] = round_off_floor * *std::max_element(a.begin(), a.end());
        std::nth_element(a.begin(), a.begin() + static_cast<long>(a.size() / 2), a.end());
        median[i] = a[a.size() / 2];
      }
    std::vector<GrowthFit> fits;
    for (std::size_t m = 0; m < k_.size(); ++m)
      {
        std::vector<double> a = amplitude_series(m);
        for (std::size_t i = 0; i < a.size(); ++i)
          if (a[i] < floor[i])
            a[i] = 0; // skipped by the fit like any A ≤ 0
        GrowthFit fit = fit_exponential_growth(times_, a, amplitude_limit_factor / k_[m], options);
        if (fit.valid)
          {
            const auto end = static_cast<std::size_t>(
              std::lower_bound(times_.begin(), times_.end(), fit.t_end) - times_.begin());
            fit.valid = a[end] >= resolved_factor * median[end];
          }
        fits.push_back(fit);
      }
    return fits;
  }

  std::size_t InterfaceHistory::fastest_growing_mode(const std::vector<GrowthFit> &fits) const
  {
    if (fits.size() != k_.size())
      reject_argument("InterfaceHistory::fastest_growing_mode", "number of fits",
                      static_cast<double>(fits.size()),
                      ("[" + std::to_string(k_.size()) + ", " + std::to_string(k_.size()) +
                       "] (one per mode)")
                        .c_str());
    std::size_t best = fits.size();
    for (std::size_t m = 0; m < fits.size(); ++m)
      if (fits[m].valid && (best == fits.size() || fits[m].growth_rate > fits[best].growth_rate))
        best = m;
    if (best == fits.size())
      throw NumericalFailure("InterfaceHistory::fastest_growing_mode: none of the " +
                             std::to_string(fits.size()) + " modes over " +
                             std::to_string(times_.size()) +
                             " times has a valid exponential growth fit");
    return best;
  }

  std::size_t InterfaceHistory::dominant_mode(std::size_t time_index) const
  {
    if (time_index >= times_.size())
      reject_argument("InterfaceHistory::dominant_mode", "time index",
                      static_cast<double>(time_index),
                      ("[0, " + std::to_string(times_.size()) + ")").c_str());
    const std::vector<double> &a = amplitudes_[time_index];
    return static_cast<std::size_t>(std::max_element(a.begin(), a.end()) - a.begin());
  }
} // namespace granular::analysis
