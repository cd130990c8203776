#ifndef granular_dem_checkpoint_h
#define granular_dem_checkpoint_h

/**
 * @file
 * Checkpoint/restart of a DemSystem (DemSystem::save_checkpoint and
 * load_checkpoint). The file holds the complete dynamic state: time, step,
 * time step, the domain with its Lees–Edwards offset, every particle array
 * (id, species, radius, mass, x, v, ω, the forces and torques of the last
 * evaluation, active and glued flags), walls, wall histories, the container's
 * WallMotion, glued groups
 * and their velocities, lost ids, the neighbour list with every pair's
 * tangential spring and the build positions, and the last pair forces. A run
 * restarted from it continues bit for bit (tested): nothing is recomputed on
 * load. What is not in the file comes from the parameters of the system it is
 * loaded into (species, contact law, settings), and is checked against a
 * fingerprint; the external force hook must be set again.
 *
 * Format (native byte order, IEEE doubles): 8-byte magic "GRDEMCKP", uint32
 * version (2), uint32 byte-order mark 0x01020304, uint64 payload length,
 * uint64 FNV-1a hash of the payload, then the payload. Written to a
 * temporary file and renamed into place (io::AtomicFile), so a crash never
 * leaves a half-written checkpoint. A truncated, corrupt, foreign or
 * incompatible file is an InputError naming the file.
 *
 * Scenes keep their own state (e.g. a LoadServo velocity, a sweep index) in
 * the `extras`: named vectors of doubles stored in the same file.
 */

#include <map>
#include <string>
#include <vector>

namespace granular::dem
{
  using CheckpointExtras = std::map<std::string, std::vector<double>>;

  /// 2 adds the container's WallMotion after the wall histories; version 1
  /// files (static container) are still read.
  constexpr unsigned checkpoint_version = 2;
} // namespace granular::dem

#endif
