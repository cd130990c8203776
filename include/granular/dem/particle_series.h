#ifndef granular_dem_particle_series_h
#define granular_dem_particle_series_h

/**
 * @file
 * The ParaView series of a DEM scene's particles: snapshots/particles_<n>.vtu
 * (write_vtu) under an output folder, listed by time in a .pvd collection
 * there, rewritten at every snapshot so that an interrupted run keeps a
 * readable series.
 */

#include <granular/dem/particles.h>
#include <granular/io/pvd.h>

#include <filesystem>
#include <string>

namespace granular::dem
{
  class ParticleSeries
  {
  public:
    /// Creates <directory>/snapshots and the collection <directory>/<pvd_name>;
    /// writes nothing at all when not `enabled` (the non-root ranks).
    ParticleSeries(const std::filesystem::path &directory, const std::string &pvd_name, bool enabled);
    /// Writes the next snapshot of `particles` at `time` [s].
    void add(double time, const ParticleSet &particles);
    int  count() const { return n; }

  private:
    std::filesystem::path directory;
    io::PvdCollection     pvd;
    bool                  enabled;
    int                   n = 0;
  };
} // namespace granular::dem

#endif
