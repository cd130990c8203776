// The rayleigh_taylor run's record and its checkpoint form.
#include "rayleigh_taylor_record.h"

#include "scene_checkpoint.h"

#include <granular/core/errors.h>

#include <cmath>

namespace granular
{
  namespace
  {
    const char *const series_files[] = {"rt-statistics.txt", "rt-interface.txt", "rt-spectrum.txt",
                                        "rt-pressure.txt"};
  } // namespace

  void RayleighTaylorRecord::add_sample(const double t, const analysis::InterfaceProfile &profile,
                                        const analysis::Spectrum &s, const double interface_pressure)
  {
    times.push_back(t);
    spectra.push_back(s);
    profiles.push_back(profile);
    amplitude.push_back(analysis::interface_amplitude(profile));
    pressure.push_back(interface_pressure);
    for (std::size_t i = 0; i < profile.x.size(); ++i)
      interface.add_row({t, profile.x[i], profile.z[i]});
    for (std::size_t m = 0; m < s.k.size(); ++m)
      spectrum.add_row({t, s.k[m], s.amplitude[m]});
  }

  std::map<std::string, double> RayleighTaylorRecord::checkpoint_numbers() const
  {
    return {{"record_volume0_heavy", volume0_heavy},
            {"record_volume0_light", volume0_light},
            {"record_max_volume_error_heavy", max_volume_error_heavy},
            {"record_max_volume_error_light", max_volume_error_light},
            {"record_max_overshoot", max_overshoot},
            {"record_max_undershoot", max_undershoot},
            {"record_v_rms_max", v_rms_max},
            {"record_t_at_v_rms_max", t_at_v_rms_max},
            {"record_dofs_max", double(dofs_max)},
            {"record_steps", double(steps)},
            {"record_linear", double(linear)},
            {"record_nonlinear", double(nonlinear)},
            {"record_rejected", double(rejected)},
            {"record_tracked_mode", double(tracked_mode)}};
  }

  std::map<std::string, std::string> RayleighTaylorRecord::checkpoint_files() const
  {
    io::Table p({"time_s", "pressure_Pa"});
    for (std::size_t i = 0; i < times.size(); ++i)
      p.add_row({times[i], pressure[i]});
    return {{series_files[0], scene_checkpoint::exact_text(statistics)},
            {series_files[1], scene_checkpoint::exact_text(interface)},
            {series_files[2], scene_checkpoint::exact_text(spectrum)},
            {series_files[3], scene_checkpoint::exact_text(p)}};
  }

  void RayleighTaylorRecord::restore(const std::map<std::string, double>      &numbers,
                                     const std::map<std::string, std::string> &files,
                                     const std::filesystem::path              &where)
  {
    for (const char *name : series_files)
      if (files.count(name) == 0)
        throw InputError("Resume from checkpoint: " + (where / name).string() +
                         " is missing: not a checkpoint of rayleigh_taylor");
    for (const auto &[key, value] : checkpoint_numbers())
      if (numbers.count(key) == 0 || !(numbers.at(key) >= 0))
        throw InputError("Resume from checkpoint: " + (where / "state").string() + " lacks '" + key +
                         "' (or it is negative): not a checkpoint of this version of rayleigh_taylor");
    const auto n = [&](const char *key) { return numbers.at(key); };
    volume0_heavy          = n("record_volume0_heavy");
    volume0_light          = n("record_volume0_light");
    max_volume_error_heavy = n("record_max_volume_error_heavy");
    max_volume_error_light = n("record_max_volume_error_light");
    max_overshoot          = n("record_max_overshoot");
    max_undershoot         = n("record_max_undershoot");
    v_rms_max              = n("record_v_rms_max");
    t_at_v_rms_max         = n("record_t_at_v_rms_max");
    dofs_max               = static_cast<unsigned long>(n("record_dofs_max"));
    steps                  = static_cast<unsigned long>(n("record_steps"));
    linear                 = static_cast<unsigned long>(n("record_linear"));
    nonlinear              = static_cast<unsigned long>(n("record_nonlinear"));
    rejected               = static_cast<unsigned long>(n("record_rejected"));
    tracked_mode           = static_cast<std::size_t>(n("record_tracked_mode"));

    scene_checkpoint::read_exact_text(files.at(series_files[0]), statistics, where / series_files[0]);
    io::Table profile_rows(interface.column_names()), spectrum_rows(spectrum.column_names()), p({"time_s", "pressure_Pa"});
    scene_checkpoint::read_exact_text(files.at(series_files[1]), profile_rows, where / series_files[1]);
    scene_checkpoint::read_exact_text(files.at(series_files[2]), spectrum_rows, where / series_files[2]);
    scene_checkpoint::read_exact_text(files.at(series_files[3]), p, where / series_files[3]);
    // The samples in time order, each from its rows of the two series.
    std::size_t i = 0, j = 0;
    for (std::size_t s = 0; s < p.n_rows(); ++s)
      {
        const double              t = p.at(s, 0);
        analysis::InterfaceProfile profile;
        profile.sampling = analysis::Sampling::cell_centres;
        for (; i < profile_rows.n_rows() && profile_rows.at(i, 0) == t; ++i)
          profile.x.push_back(profile_rows.at(i, 1)), profile.z.push_back(profile_rows.at(i, 2));
        analysis::Spectrum spec;
        for (; j < spectrum_rows.n_rows() && spectrum_rows.at(j, 0) == t; ++j)
          spec.k.push_back(spectrum_rows.at(j, 1)), spec.amplitude.push_back(spectrum_rows.at(j, 2));
        if (spec.k.empty())
          throw InputError("Resume from checkpoint: " + (where / series_files[2]).string() +
                           " has no spectrum at t = " + std::to_string(t) + " s");
        add_sample(t, profile, spec, p.at(s, 1));
      }
    if (times.empty())
      throw InputError("Resume from checkpoint: " + (where / series_files[3]).string() + " holds no sample");
    if (i != profile_rows.n_rows() || j != spectrum_rows.n_rows())
      throw InputError("Resume from checkpoint: " + (where / series_files[1]).string() +
                       ": rows at times that are not sample times (the series do not match)");
    if (tracked_mode >= spectra.front().k.size())
      throw InputError("Resume from checkpoint: " + (where / "state").string() +
                       ": record_tracked_mode is not a mode of the spectrum");
  }
} // namespace granular
