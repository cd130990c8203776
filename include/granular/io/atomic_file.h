#ifndef granular_io_atomic_file_h
#define granular_io_atomic_file_h

/**
 * @file
 * Writes a file under a temporary name in the same directory and renames it
 * into place on commit(), so an interrupted run never leaves a half-written
 * file behind (README.md, exit codes). If commit() is never called (an exception,
 * a crash) the temporary file is removed and the old file, if any, stays.
 */

#include <filesystem>
#include <fstream>
#include <string>

namespace granular::io
{
  class AtomicFile
  {
  public:
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &operator=(const AtomicFile &) = delete;

    std::ofstream &stream() { return out; }
    /// Flushes, closes and renames the temporary file to the target name.
    void commit();

  private:
    std::filesystem::path target;
    std::filesystem::path temporary;
    std::ofstream         out;
    bool                  committed = false;
  };

  /**
   * Removes the temporary files that writers killed without warning
   * (kill -9, a node lost) left in `dir`: hidden ".NAME.tmp.PID" files (and
   * the "_fixed.data", "_variable.data" and ".info" files that a mesh saved
   * under such a name comes with) whose
   * process no longer runs (a live writer's file is left alone). Returns
   * how many were removed. A resumed run calls it before writing.
   */
  std::size_t remove_stale_temporaries(const std::filesystem::path &dir);

  /// Convenience: atomically write `content` to `target`.
  void write_file_atomically(const std::filesystem::path &target, const std::string &content);
} // namespace granular::io

#endif
