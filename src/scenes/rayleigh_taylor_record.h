#ifndef granular_scenes_rayleigh_taylor_record_h
#define granular_scenes_rayleigh_taylor_record_h

// What a rayleigh_taylor run collects at its output times, and the form it
// takes in a restart checkpoint (the series as exact text, the running
// figures as numbers), so that a resumed run reports what the uninterrupted
// run would have.

#include <granular/analysis/interface.h>
#include <granular/analysis/spectrum.h>
#include <granular/io/csv.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace granular
{
  struct RayleighTaylorRecord
  {
    io::Table statistics{{"step", "time_s", "time_step_s", "cfl_time_step_s", "v_rms_m_per_s", "u_max_m_per_s",
                          "volume_heavy_m", "volume_light_m", "volume_error_heavy", "volume_error_light",
                          "phase_min", "phase_max", "interface_amplitude_m", "amplitude_k_c_m", "dofs",
                          "nonlinear_iterations", "linear_iterations", "phase_iterations", "gas_iterations",
                          "rejected_attempts", "wall_time_s"}};
    io::Table interface{{"time_s", "x_m", "z_m"}};
    io::Table spectrum{{"time_s", "k_per_m", "amplitude_m"}};
    std::vector<double>                     times;
    std::vector<analysis::Spectrum>         spectra;
    std::vector<analysis::InterfaceProfile> profiles;
    std::vector<double>                     pressure;  ///< mean contact pressure on the interface [Pa]
    std::vector<double>                     amplitude; ///< max − min of z(x) [m]
    double        volume0_heavy = 0, volume0_light = 0;
    double        max_volume_error_heavy = 0, max_volume_error_light = 0;
    double        max_overshoot = 0, max_undershoot = 0;
    double        v_rms_max = 0, t_at_v_rms_max = 0;
    unsigned long dofs_max = 0, steps = 0, linear = 0, nonlinear = 0, rejected = 0;
    double        gas_wall_time = 0; ///< [s] in the Darcy gas' solves (this process)
    std::size_t   tracked_mode = 0; ///< the column amplitude_k_c_m follows

    /// One output time: the profile, its spectrum and the interface pressure.
    void add_sample(double t, const analysis::InterfaceProfile &profile, const analysis::Spectrum &spectrum,
                    double interface_pressure);

    /// The checkpoint form: numbers (prefixed "record_") and files.
    std::map<std::string, double>      checkpoint_numbers() const;
    std::map<std::string, std::string> checkpoint_files() const;
    /// Restores what checkpoint_numbers()/checkpoint_files() wrote; InputError
    /// naming the file under `where` if something is missing or malformed.
    void restore(const std::map<std::string, double> &numbers, const std::map<std::string, std::string> &files,
                 const std::filesystem::path &where);
  };
} // namespace granular

#endif
