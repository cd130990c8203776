#ifndef granular_continuum_checkpoint_directory_h
#define granular_continuum_checkpoint_directory_h

// Private to src/continuum: the on-disk form of a restart checkpoint, shared
// by TimeStepper (one flow) and TwoPhaseFlow (flow and phase field).
//
// Layout of <dir>/checkpoint:
//   mesh, mesh.info, mesh_fixed.data   p4est forest + the vectors attached
//                                      to it (Triangulation::save after the
//                                      owners' SolutionTransfers registered)
//   state                              "key value" lines, values as C99
//                                      hexadecimal floats (bit-exact)
//   the caller's files                 (a scene's series, its parameters)
//   manifest                           "granular-checkpoint 1", then one
//                                      line "file|caller NAME SIZE FNV-1a"
//                                      per file; written last
// Written into <dir>/checkpoint.new, then: checkpoint → checkpoint.old,
// checkpoint.new → checkpoint, remove checkpoint.old. Whatever moment the
// run is killed, one of checkpoint or checkpoint.old is complete (a
// directory with a manifest is), and the first complete one is taken. It is
// checked before use: version, every file's presence, size and checksum
// (a truncated, emptied or overwritten file), every state value finite and
// the owner's keys present.

#include <mpi.h>

#include <filesystem>
#include <functional>
#include <map>
#include <granular/continuum/checkpoint_location.h>

#include <string>
#include <vector>

namespace granular::continuum::checkpoint
{
  /// InputError "Resume from checkpoint: <file>: <why> (damaged ...)".
  [[noreturn]] void refuse(const std::filesystem::path &file, const std::string &why);

  /// Writes dir/checkpoint atomically. Collective: `save_mesh(fresh)` runs
  /// on every rank and must write the p4est files into `fresh` (the owner
  /// prepares its SolutionTransfers first); rank 0 then writes the state,
  /// the caller's `files` (plain names) and the manifest.
  void write(const std::filesystem::path                            &dir,
             MPI_Comm                                                comm,
             const std::function<void(const std::filesystem::path &)> &save_mesh,
             const std::map<std::string, double>                    &state,
             const std::map<std::string, std::string>               &files);

  /// The owner's range checks of the state values (refuse() on the first
  /// bad one), given the state file and its values.
  using StateCheck = std::function<void(const std::filesystem::path &, const std::map<std::string, double> &)>;

  /// Reads and checks the newest complete checkpoint of dir: the manifest,
  /// every state value a finite number, each of `required` present, then
  /// `check` (an edited value gets its own message before the checksum's),
  /// then every file's size and checksum. Returns the state; `files`, if
  /// given, receives the caller's files. InputError naming the file if
  /// anything is wrong or there is no complete checkpoint.
  std::map<std::string, double> read(const std::filesystem::path        &dir,
                                     const std::vector<std::string>     &required,
                                     const StateCheck                   &check,
                                     std::map<std::string, std::string> *files);

  /// `state[key]` is a whole number in [lo, hi].
  bool whole(const std::map<std::string, double> &state, const std::string &key, double lo, double hi);
} // namespace granular::continuum::checkpoint

#endif
