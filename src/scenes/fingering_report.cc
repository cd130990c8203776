#include "fingering_report.h"

#include <granular/core/errors.h>
#include <granular/core/run_context.h>
#include <granular/io/csv.h>
#include <granular/io/json.h>
#include <granular/io/plot.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace granular
{
  namespace
  {
    void write_plots(RunContext &ctx, const FingeringSamples &r, const analysis::InterfaceHistory &history,
                     const analysis::FingeringAnalysis &fa, const FingeringTheory &theory,
                     const FingeringReportOptions &o)
    {
      const std::vector<analysis::GrowthFit> &fits   = fa.fits;
      const std::size_t                       mode_c = fa.mode_c;
      // Interface snapshots, evenly spaced in time (thesis Fig. 6.3/6.4).
      io::Plot          snap("Interface z(x)", "x [mm]", "z [mm]");
      const std::size_t n = r.profiles.size();
      for (unsigned int j = 0; j < o.snapshots && n > 0; ++j)
        {
          const std::size_t   i = o.snapshots == 1 ? n - 1 : j * (n - 1) / (o.snapshots - 1);
          std::vector<double> x, z;
          for (std::size_t p = 0; p < r.profiles[i].x.size(); ++p)
            x.push_back(1e3 * r.profiles[i].x[p]), z.push_back(1e3 * r.profiles[i].z[p]);
          std::ostringstream label;
          label << "t = " << r.times[i] << " s";
          snap.add({label.str(), x, z, "-"});
          if (o.snapshots == 1)
            break;
        }
      snap.write_png(ctx.path(o.plot_prefix + "-interface.png"));

      // A(k_c, t) and its fit (thesis Fig. 6.5).
      const std::vector<double>  t = history.times(), a = history.amplitude_series(mode_c);
      const analysis::GrowthFit &f = fits[mode_c];
      std::ostringstream         title;
      title << "Amplitude of lambda = " << 1e3 / history.wavenumbers()[mode_c] << " mm";
      io::Plot amp(title.str(), "t [s]", "A(k, t) [m]");
      amp.add({"simulation", t, a, "o"});
      if (f.points > 0)
        {
          std::vector<double> tf, af;
          for (double tt = f.onset_time; tt <= f.t_end * (1 + 1e-12); tt += (f.t_end - f.onset_time) / 50 + 1e-300)
            tf.push_back(tt), af.push_back(std::exp(f.log_amplitude0 + f.growth_rate * tt));
          std::ostringstream l;
          l << "fit: n = " << f.growth_rate << " 1/s, onset " << f.onset_time << " s";
          amp.add({l.str(), tf, af, "-"});
          amp.add({"plateau", {t.front(), f.onset_time}, {f.plateau, f.plateau}, "--"});
        }
      amp.log_y();
      amp.write_png(ctx.path(o.plot_prefix + "-amplitude.png"));

      // n(k) against the theory for the same box (thesis Fig. 6.6).
      io::Plot            disp("Growth rate n(k)", "k [1/mm]", "n [1/s]");
      std::vector<double> ks, ns, es;
      for (std::size_t m = 0; m < fits.size(); ++m)
        if (fits[m].valid)
          ks.push_back(1e-3 * history.wavenumbers()[m]), ns.push_back(fits[m].growth_rate),
            es.push_back(fits[m].growth_rate_error);
      disp.add({"simulation (valid fits)", ks, ns, "o", es});
      if (theory.available)
        {
          std::vector<double> kt;
          for (const double k : theory.k_per_m)
            kt.push_back(1e-3 * k);
          disp.add({"linear theory, same box", kt, theory.n_per_s, "s-"});
        }
      disp.write_png(ctx.path(o.plot_prefix + "-dispersion.png"));
    }

    /// Y of a sample with the whole contrast φ(ρ_H − ρ_L) g.
    double full_contrast_yield(stability::YieldInput yi, double pressure, const FingeringReportOptions &o)
    {
      yi.g = o.full_gravity > 0 ? o.full_gravity : o.yield.g;
      return stability::yield_parameter(yi, pressure);
    }

    /// n(k) of every mode beside the theory's for the same box (growth-rates.csv).
    io::Table dispersion_table(const analysis::FingeringAnalysis &fa, const FingeringTheory &theory)
    {
      const std::vector<analysis::GrowthFit> &fits = fa.fits;
      const auto                             &k    = fa.k;
      io::Table dispersion({"k_per_m", "n_simulated_per_s", "n_error_per_s", "valid", "onset_time_s",
                            "n_theory_per_s"});
      for (std::size_t m = 0; m < k.size(); ++m)
        {
          double n_theory = 0;
          if (theory.available)
            for (std::size_t j = 0; j < theory.k_per_m.size(); ++j)
              if (std::abs(theory.k_per_m[j] - k[m]) < 1e-9 * k[m])
                n_theory = theory.n_per_s[j];
          dispersion.add_row({k[m], fits[m].growth_rate, fits[m].growth_rate_error, fits[m].valid ? 1.0 : 0.0,
                              fits[m].onset_time, n_theory});
        }
      return dispersion;
    }

    /// The dominant wavelength late in the linear regime and Y over it.
    void write_linear_regime(io::Json &s, const analysis::FingeringAnalysis &fa, const FingeringSamples &r,
                             const FingeringReportOptions &o)
    {
      if (fa.dominant_k.empty())
        return;
      // Thesis observation (i): the dominant wavelength settles and stays.
      const std::size_t half = fa.dominant_k.size() / 2;
      double            lo = fa.dominant_k[half], hi = lo;
      for (std::size_t i = half; i < fa.dominant_k.size(); ++i)
        lo = std::min(lo, fa.dominant_k[i]), hi = std::max(hi, fa.dominant_k[i]);
      s["dominant_lambda_mm_late_linear"]   = std::vector<double>{1e3 / hi, 1e3 / lo};
      s["dominant_lambda_mm_at_linear_end"] = 1e3 / fa.dominant_k.back();
      // Y over the linear regime, sample by sample with that sample's
      // dominant wavelength: where no mode grows it says how far the bed
      // was from yielding; the median is robust to a vibrated bed's
      // breathing pressure. dominant_k starts at the fit start time.
      const std::size_t   first = fa.first_sample, n = r.times.size();
      std::vector<double> Y, Y_full;
      for (std::size_t j = 0; j < fa.dominant_k.size() && first + j < n; ++j)
        {
          stability::YieldInput yi = o.yield;
          yi.lambda_c              = 1.0 / fa.dominant_k[j];
          const double y           = stability::yield_parameter(yi, r.pressure[first + j]);
          if (std::isfinite(y)) // no contact pressure: nothing holds the interface
            {
              Y.push_back(y);
              Y_full.push_back(full_contrast_yield(yi, r.pressure[first + j], o));
            }
        }
      const auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
      };
      if (!Y.empty())
        {
          s["Y_linear_regime_median"]               = median(Y);
          s["Y_linear_regime_median_full_contrast"] = median(Y_full);
        }
    }

    /// The fit of the mode nearest the seeded wavelength, against the theory's n.
    void write_seeded_mode(io::Json &s, const analysis::FingeringAnalysis &fa, const io::Table &dispersion,
                           const FingeringReportOptions &o)
    {
      const std::vector<analysis::GrowthFit> &fits = fa.fits;
      const auto                             &k    = fa.k;
      std::size_t                             ms   = 0;
      for (std::size_t m = 0; m < k.size(); ++m)
        if (std::abs(1 / k[m] - o.seeded_wavelength) < std::abs(1 / k[ms] - o.seeded_wavelength))
          ms = m;
      s["seeded_mode_lambda_mm"]     = 1e3 / k[ms];
      s["seeded_mode_n_per_s"]       = fits[ms].growth_rate;
      s["seeded_mode_n_error_per_s"] = fits[ms].growth_rate_error;
      s["seeded_mode_fit_valid"]     = fits[ms].valid;
      s["seeded_mode_fit_window_s"]  = std::vector<double>{fits[ms].t_begin, fits[ms].t_end};
      const double nt                = dispersion.at(ms, 5);
      if (nt > 0)
        {
          s["seeded_mode_n_theory_per_s"] = nt;
          s["seeded_mode_relative_error"] = (fits[ms].growth_rate - nt) / nt;
        }
    }

    /// k_c, n_c, the onset and Y at the onset of the fastest growing mode.
    void write_growing_mode(io::Json &s, const FingeringReport &report, const io::Table &dispersion,
                            const FingeringTheory &theory, const FingeringSamples &r, const FingeringReportOptions &o)
    {
      const analysis::FingeringAnalysis &fa     = report.analysis;
      const auto                        &k      = fa.k;
      const std::size_t                  mode_c = fa.mode_c;
      const analysis::GrowthFit         &f      = fa.fits[mode_c];
      s["k_c_per_mm"]                    = k[mode_c] * 1e-3;
      s["lambda_c_mm"]                   = 1e3 / k[mode_c];
      s["k_c_interpolated_per_mm"]       = fa.k_c_interpolated * 1e-3;
      s["k_c_interpolated_error_per_mm"] = fa.k_c_interpolated_error * 1e-3;
      s["lambda_c_interpolated_mm"]      = 1e3 / fa.k_c_interpolated;
      s["n_c_per_s"]                     = f.growth_rate;
      s["n_c_error_per_s"]               = f.growth_rate_error;
      s["onset_time_s"]                  = f.onset_time;
      s["fit_window_s"]                  = std::vector<double>{f.t_begin, f.t_end};
      if (theory.available && dispersion.at(mode_c, 5) > 0)
        s["n_c_relative_error_to_theory"] = (f.growth_rate - dispersion.at(mode_c, 5)) / dispersion.at(mode_c, 5);
      // Y at onset: the mean granular pressure on the interface then,
      // with the measured λ_c.
      const auto &times = report.history.times();
      std::size_t i     = 0;
      while (i + 1 < times.size() && times[i + 1] <= f.onset_time)
        ++i;
      stability::YieldInput yi = o.yield;
      yi.lambda_c              = 1.0 / k[mode_c];
      s["interface_pressure_at_onset_Pa"] = r.pressure[i];
      s["Y_at_onset"]                     = stability::yield_parameter(yi, r.pressure[i]);
      s["Y_at_onset_full_contrast"]       = full_contrast_yield(yi, r.pressure[i], o);
    }
  } // namespace

  FingeringReport write_fingering_report(RunContext &ctx, const FingeringSamples &r, const FingeringTheory &theory,
                                         const FingeringReportOptions &o)
  {
    const std::size_t n = r.times.size();
    if (r.spectra.size() != n || r.profiles.size() != n || r.pressure.size() != n || r.amplitude.size() != n)
      throw InternalError("write_fingering_report: samples of different lengths");
    io::Json       &s = ctx.summary();
    FingeringReport report;
    for (std::size_t i = 0; i < n; ++i)
      report.history.add(r.times[i], r.spectra[i]);
    report.analysis = analysis::analyse_fingering(report.history, r.amplitude, o.fit);
    const analysis::FingeringAnalysis &fa = report.analysis;
    const io::Table dispersion = dispersion_table(fa, theory);
    s["fit_samples_window_s"] = std::vector<double>{fa.fit_begin, fa.linear_regime_end};
    s["linear_regime_left"]   = fa.linear_regime_cut;
    if (!fa.why_not.empty())
      s["fit"] = fa.why_not;
    write_linear_regime(s, fa, r, o);
    s["minimum_wavelength_mm"] = 1e3 * o.fit.minimum_wavelength;
    if (o.seeded_wavelength > 0)
      write_seeded_mode(s, fa, dispersion, o);
    s["fingering"] = fa.growing;
    if (fa.growing)
      write_growing_mode(s, report, dispersion, theory, r, o);
    else
      s["k_c_per_mm"] = 0.0;
    if (ctx.is_root())
      {
        dispersion.write_csv(ctx.path("growth-rates.csv"));
        write_plots(ctx, r, report.history, fa, theory, o);
      }
    return report;
  }
} // namespace granular
