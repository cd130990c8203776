#include <granular/io/atomic_file.h>

#include <cerrno>
#include <regex>
#include <signal.h>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace granular::io
{
  AtomicFile::AtomicFile(std::filesystem::path target_)
    : target(std::move(target_))
  {
    // Hidden, process-unique temporary name in the target's own directory,
    // so the final rename never crosses a file system.
    temporary = target.parent_path() /
                ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
    out.open(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot open '" + temporary.string() + "' for writing");
    out.precision(17);
  }

  std::size_t remove_stale_temporaries(const std::filesystem::path &dir)
  {
    static const std::regex temporary_name(R"(\..+\.tmp\.([0-9]+)(_fixed\.data|_variable\.data|\.info)?)");
    std::size_t             removed = 0;
    std::error_code         ignored;
    for (const auto &entry : std::filesystem::directory_iterator(dir, ignored))
      {
        std::smatch      m;
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file(ignored) || !std::regex_match(name, m, temporary_name))
          continue;
        // kill(pid, 0) fails with ESRCH only when no such process exists.
        const long pid = std::stol(m[1].str());
        if (pid > 0 && pid != long(::getpid()) && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH)
          removed += std::filesystem::remove(entry.path(), ignored) ? 1 : 0;
      }
    return removed;
  }

  AtomicFile::~AtomicFile()
  {
    if (!committed)
      {
        out.close();
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
      }
  }

  void AtomicFile::commit()
  {
    out.flush();
    const bool ok = bool(out);
    out.close();
    if (!ok)
      throw std::runtime_error("write error on '" + temporary.string() + "'");
    std::filesystem::rename(temporary, target);
    committed = true;
  }

  void write_file_atomically(const std::filesystem::path &target, const std::string &content)
  {
    AtomicFile f(target);
    f.stream() << content;
    f.commit();
  }
} // namespace granular::io
