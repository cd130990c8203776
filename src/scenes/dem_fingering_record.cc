// A dem_fingering record in and out of a DEM checkpoint (dem_fingering_record.h).
#include "dem_fingering_record.h"

#include <granular/core/errors.h>

#include <string>

namespace granular
{
  namespace
  {
    void put_table(const io::Table &table, const std::string &key, dem::CheckpointExtras &extras)
    {
      std::vector<double> &values = extras["record/" + key];
      values.reserve(table.n_rows() * table.n_columns());
      for (std::size_t i = 0; i < table.n_rows(); ++i)
        for (std::size_t c = 0; c < table.n_columns(); ++c)
          values.push_back(table.at(i, c));
    }

    void get_table(const dem::CheckpointExtras &extras, const std::string &key, io::Table &table,
                   const std::filesystem::path &file)
    {
      const auto it = extras.find("record/" + key);
      if (it == extras.end() || it->second.size() % table.n_columns() != 0)
        throw InputError("Resume from checkpoint: " + file.string() + " holds no " + key +
                         " table of dem_fingering: not a checkpoint of this scene");
      const std::vector<double> &v = it->second;
      for (std::size_t i = 0; i < v.size(); i += table.n_columns())
        table.add_row(std::vector<double>(v.begin() + long(i), v.begin() + long(i + table.n_columns())));
    }

    /// Rows of `table` (time in column 0) with time == t, from `row` on: their columns 1 and 2.
    void take_rows(const io::Table &table, double t, std::size_t &row, std::vector<double> &a,
                   std::vector<double> &b)
    {
      for (; row < table.n_rows() && table.at(row, 0) == t; ++row)
        a.push_back(table.at(row, 1)), b.push_back(table.at(row, 2));
    }
  } // namespace

  void DemFingeringRecord::write_series(const std::filesystem::path &dir) const
  {
    statistics.write_csv(dir / "statistics.csv");
    interface.write_csv(dir / "interface.csv");
    spectrum.write_csv(dir / "spectrum.csv");
  }

  void DemFingeringRecord::save(dem::CheckpointExtras &extras) const
  {
    put_table(statistics, "statistics", extras);
    put_table(interface, "interface", extras);
    put_table(spectrum, "spectrum", extras);
    const analysis::Sampling s = profiles.empty() ? analysis::Sampling::nodes : profiles.front().sampling;
    extras["record/sampling"]  = {double(int(s))};
  }

  void DemFingeringRecord::restore(const dem::CheckpointExtras &extras, const std::filesystem::path &file)
  {
    get_table(extras, "statistics", statistics, file);
    get_table(extras, "interface", interface, file);
    get_table(extras, "spectrum", spectrum, file);
    const auto s = extras.find("record/sampling");
    if (s == extras.end() || s->second.size() != 1)
      throw InputError("Resume from checkpoint: " + file.string() + " lacks the record's sampling");
    const auto sampling = analysis::Sampling(int(s->second[0]));
    times         = statistics.column("time_s");
    pressure      = statistics.column("interface_pressure_Pa");
    amplitude     = statistics.column("interface_amplitude_smoothed_m");
    raw_amplitude = statistics.column("interface_amplitude_m");
    if (!times.empty())
      solid_fraction0 = statistics.at(0, statistics.column_index("solid_fraction"));
    std::size_t row_i = 0, row_s = 0;
    for (const double t : times)
      {
        analysis::InterfaceProfile p;
        p.sampling = sampling;
        take_rows(interface, t, row_i, p.x, p.z);
        profiles.push_back(std::move(p));
        analysis::Spectrum sp;
        take_rows(spectrum, t, row_s, sp.k, sp.amplitude);
        spectra.push_back(std::move(sp));
      }
    if (row_i != interface.n_rows() || row_s != spectrum.n_rows())
      throw InputError("Resume from checkpoint: " + file.string() +
                       ": the interface or spectrum rows do not follow the sample times");
  }
} // namespace granular
