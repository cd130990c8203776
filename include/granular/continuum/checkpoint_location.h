#ifndef granular_continuum_checkpoint_location_h
#define granular_continuum_checkpoint_location_h

/**
 * @file
 * Where a run's restart checkpoint lives: dir/checkpoint, or
 * dir/checkpoint.old when the run was killed while it replaced the first
 * (a checkpoint is complete once its manifest is written). The TimeStepper
 * and the TwoPhaseFlow read from it; scenes name it in their messages.
 */
#include <filesystem>

namespace granular::continuum::checkpoint
{
  /// The newest complete checkpoint directory of dir, or empty.
  std::filesystem::path complete(const std::filesystem::path &dir);
} // namespace granular::continuum::checkpoint

#endif
