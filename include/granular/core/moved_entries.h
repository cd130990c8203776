#ifndef granular_core_moved_entries_h
#define granular_core_moved_entries_h

/**
 * @file
 * Entries that moved to another subsection keep working for one release:
 * deal.II's declare_alias() covers a new spelling within one subsection;
 * these cover a new place. The old place keeps an entry that takes any
 * text and is empty by default; a value set there is copied to the new
 * place (checked against its pattern) with a warning that names both.
 * When both places are set, the old one wins: it is the one the warning
 * points at.
 */

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace granular
{
  struct MovedEntry
  {
    std::string from, to; ///< full paths, e.g. "DEM fingering/Gas flow", "Fluidization/Gas flow"
  };

  /// Declares each `from` (call after the `to` entries are declared).
  void declare_moved_entries(dealii::ParameterHandler &prm, const std::vector<MovedEntry> &moved);

  /// Copies what was set at the old places to the new ones; InputError
  /// naming the old entry when the value does not fit the new pattern.
  void apply_moved_entries(dealii::ParameterHandler &prm, const std::vector<MovedEntry> &moved);
} // namespace granular

#endif
