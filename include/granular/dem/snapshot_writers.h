#ifndef granular_dem_snapshot_writers_h
#define granular_dem_snapshot_writers_h

/**
 * @file
 * Particle snapshots and contact lists on disk, all written atomically
 * (io/atomic_file.h):
 *  - VTK XML unstructured grid (.vtu) of points with radius, velocity,
 *    angular velocity, species and id, for ParaView (Glyph filter, scale
 *    by "radius"; the scenes list them in an io::PvdCollection, io/pvd.h);
 *  - LIGGGHTS text dumps, the format the coarse-graining module reads:
 *    atom dumps ("ITEM: ATOMS id type x y z vx vy vz radius mass") and
 *    local contact dumps ("ITEM: ENTRIES id1 id2 fx fy fz cx cy cz") as
 *    `dump custom` and `dump local` write them. LIGGGHTS types are species + 1.
 */

#include <granular/dem/system.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace granular::dem
{
  void write_vtu(const std::filesystem::path &file, const ParticleSet &particles);

  /// "ITEM: BOX BOUNDS pp pp ff": p where periodic, f where fixed.
  std::string liggghts_box_header(const Domain &domain);

  void write_liggghts_atom_dump(const std::filesystem::path &file, std::uint64_t timestep,
                                const DemSystem &system);
  /// Pair contacts; with `include_walls` also wall contacts, with id2 = -(wall index + 1)
  /// (LIGGGHTS writes those through a separate wall/gran/local compute).
  void write_liggghts_contact_dump(const std::filesystem::path &file, std::uint64_t timestep,
                                   const DemSystem &system, bool include_walls = false);
} // namespace granular::dem

#endif
