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

#include <cstddef>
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

  /**
   * The one resumable frame list of every series the project writes
   * (continuum single-phase and two-phase fields, DEM snapshots): add()
   * appends a frame and rewrites the file. A resumed run continues it
   * either from the frames its checkpoint recorded (to_text/from_text:
   * exact hexadecimal times) or, where the checkpoint records only how many
   * frames it had, from the .pvd on disk cut to that count (resume()):
   * frames a killed run wrote after its checkpoint are dropped, because the
   * resumed run writes them again. With an empty path the list is kept and
   * nothing is written (the ranks of a parallel run but the first).
   */
  class PvdCollection
  {
  public:
    explicit PvdCollection(std::filesystem::path pvd_file, std::vector<PvdFrame> frames = {});
    /// The first `n_frames` frames of the .pvd on disk (fewer if it has fewer).
    static PvdCollection resume(std::filesystem::path pvd_file, std::size_t n_frames);
    /// Records `file` (relative to the .pvd's folder) at `time` [s].
    void add(double time, const std::string &file);
    /// Frame `index` becomes (time, file) and the frames after it go (a
    /// study that writes cycle by cycle); index = size() appends.
    void set(std::size_t index, double time, const std::string &file);
    const std::vector<PvdFrame>     &frames() const { return list; }
    const std::filesystem::path     &path() const { return file; }
    std::size_t                      size() const { return list.size(); }
    /// "time file" per line, times in hexadecimal (read back exactly).
    std::string                  to_text() const;
    static std::vector<PvdFrame> from_text(const std::string &text);

  private:
    std::filesystem::path file;
    std::vector<PvdFrame> list;
  };
} // namespace granular::io

#endif
