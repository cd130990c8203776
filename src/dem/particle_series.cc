#include <granular/dem/particle_series.h>
#include <granular/dem/snapshot_writers.h>

namespace granular::dem
{
  ParticleSeries::ParticleSeries(const std::filesystem::path &directory, const std::string &pvd_name, bool enabled)
    : directory(directory)
    , pvd(directory / pvd_name)
    , enabled(enabled)
  {
    if (enabled)
      std::filesystem::create_directories(directory / "snapshots");
  }

  void ParticleSeries::add(double time, const ParticleSet &particles)
  {
    if (!enabled)
      return;
    const std::string name = "snapshots/particles_" + std::to_string(n++) + ".vtu";
    write_vtu(directory / name, particles);
    pvd.add(time, name);
  }
} // namespace granular::dem
