#ifndef granular_io_pvd_h
#define granular_io_pvd_h

/**
 * @file
 * The one ParaView .pvd writer of the project: every scene's field or
 * particle series (continuum PVTU frames, DEM VTU snapshots) is listed by
 * physical time, ParaView's time axis. A study without time (a refinement
 * sweep) lists its frames by cycle number instead. The file is rewritten
 * atomically after every frame, so an interrupted run leaves a complete
 * collection of what it wrote.
 */

#include <filesystem>
#include <string>
#include <vector>

namespace granular::io
{
  /// One frame: its time [s] (or cycle) and its file, relative to the .pvd's folder.
  struct PvdFrame
  {
    double      time = 0.0;
    std::string file;
  };

  /// Writes the collection (times with 17 significant digits) atomically.
  void write_pvd(const std::filesystem::path &pvd_file, const std::vector<PvdFrame> &frames);

  /// The frames of a .pvd written by write_pvd, in file order; empty if
  /// there is no such file. A resumed run continues its series from it.
  std::vector<PvdFrame> read_pvd(const std::filesystem::path &pvd_file);

  /// A growing collection: add() appends a frame and rewrites the file.
  class PvdCollection
  {
  public:
    explicit PvdCollection(std::filesystem::path pvd_file, std::vector<PvdFrame> frames = {});
    /// Records `file` (relative to the .pvd's folder) at `time` [s].
    void add(double time, const std::string &file);
    const std::vector<PvdFrame> &frames() const { return list; }

  private:
    std::filesystem::path file;
    std::vector<PvdFrame> list;
  };
} // namespace granular::io

#endif
