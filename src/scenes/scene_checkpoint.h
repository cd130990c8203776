#ifndef granular_scenes_scene_checkpoint_h
#define granular_scenes_scene_checkpoint_h

// What a scene puts into a restart checkpoint besides the solver's state,
// shared by the scenes that resume (chute_startup, rayleigh_taylor): its
// parameters (a resume must not change what the result depends on) and its
// series as exact text (hexadecimal floats), so that a resumed run writes
// the uninterrupted run's files.

#include <granular/io/csv.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace granular::scene_checkpoint
{
  /// Every entry as "Section/Entry" -> value, without the `resumable` ones
  /// (those a resumed run may set otherwise: End time, output intervals).
  std::map<std::string, std::string> result_parameters(const dealii::ParameterHandler &prm,
                                                       const std::vector<std::string>  &resumable);

  /// "Section/Entry = value" lines, and back.
  std::string                        as_lines(const std::map<std::string, std::string> &entries);
  std::map<std::string, std::string> from_lines(const std::string &text);

  /// InputError unless `now` equals the parameters of the checkpoint's
  /// `file` (its text `then`, as_lines()); values compare as typed, numbers
  /// by value ("0.05" = "5e-2"). The message lists every difference and the
  /// entries that may differ.
  void require_same_parameters(const std::map<std::string, std::string> &now, const std::string &then,
                               const std::filesystem::path &file, const std::vector<std::string> &resumable);

  /// A table as exact text (hexadecimal floats).
  std::string exact_text(const io::Table &table);
  /// The rows of exact_text() appended to `table` (same columns);
  /// InputError naming `file` if the text is not such a table.
  void read_exact_text(const std::string &text, io::Table &table, const std::filesystem::path &file);
} // namespace granular::scene_checkpoint

#endif
