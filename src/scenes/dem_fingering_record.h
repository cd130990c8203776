#ifndef granular_scenes_dem_fingering_record_h
#define granular_scenes_dem_fingering_record_h

// What a dem_fingering run collects at its output times, and how it travels
// in a restart checkpoint. The three tables hold everything: the analysis
// vectors (times, spectra, profiles, pressures, amplitudes) are rebuilt
// from their rows, so a resumed run analyses exactly the uninterrupted
// run's samples.

#include <granular/analysis/interface.h>
#include <granular/analysis/spectrum.h>
#include <granular/dem/checkpoint.h>
#include <granular/io/csv.h>

#include <filesystem>
#include <vector>

namespace granular
{
  struct DemFingeringRecord
  {
    io::Table statistics{{"time_s", "step", "container_offset_m", "interface_mean_m", "interface_amplitude_m",
                          "interface_amplitude_smoothed_m", "mean_height_upper_m", "mean_height_lower_m",
                          "solid_fraction", "kinetic_energy_J", "gas_pressure_drop_Pa", "bed_weight_per_area_Pa",
                          "interface_pressure_Pa", "kinetic_pressure_upper_Pa", "kinetic_pressure_lower_Pa",
                          "yield_parameter_dominant", "lost_particles", "wall_time_s"}};
    io::Table interface{{"time_s", "x_m", "z_m"}};
    io::Table spectrum{{"time_s", "k_per_m", "amplitude_m"}};
    std::vector<double>                     times, pressure;
    std::vector<double>                     amplitude;     ///< [m] peak-to-peak of the smoothed interface
    std::vector<double>                     raw_amplitude; ///< [m] peak-to-peak of z(x)
    std::vector<analysis::Spectrum>         spectra;
    std::vector<analysis::InterfaceProfile> profiles;
    double                                  solid_fraction0 = 0;

    /// statistics.csv, interface.csv and spectrum.csv in `dir` (each atomically).
    void write_series(const std::filesystem::path &dir) const;
    /// The tables (row-major, bit for bit) and the profiles' sampling into `extras`.
    void save(dem::CheckpointExtras &extras) const;
    /// The record of save(); InputError naming `file` if `extras` does not hold one.
    void restore(const dem::CheckpointExtras &extras, const std::filesystem::path &file);
  };
} // namespace granular

#endif
