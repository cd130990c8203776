// The on-disk checkpoint (checkpoint_directory.h): atomic write, manifest
// with sizes and checksums, and the checks before a resume.
#include "checkpoint_directory.h"

#include <granular/core/errors.h>
#include <granular/core/fnv1a.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace granular::continuum::checkpoint
{
  namespace fs = std::filesystem;

  namespace
  {
    constexpr int checkpoint_version = 1;
  } // namespace

  void refuse(const fs::path &file, const std::string &why)
  {
    throw InputError("Resume from checkpoint: " + file.string() + ": " + why +
                     " (the checkpoint is damaged or not granular's; remove it to start afresh)");
  }

  namespace
  {
    /// FNV-1a 64 of the file's bytes, as 16 hex digits.
    std::string checksum(const fs::path &file)
    {
      std::ifstream in(file, std::ios::binary);
      if (!in)
        refuse(file, "cannot be read");
      std::uint64_t h = fnv1a_offset;
      char          buffer[1 << 16];
      while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
        {
          h = fnv1a(buffer, std::size_t(in.gcount()), h);
          if (!in)
            break;
        }
      std::ostringstream s;
      s << std::hex << std::setw(16) << std::setfill('0') << h;
      return s.str();
    }

    struct ManifestEntry
    {
      bool          callers = false; ///< a file of the caller's, not the stepper's
      std::uintmax_t size   = 0;
      std::string   hash;
    };

    std::map<std::string, ManifestEntry> read_manifest(const fs::path &from)
    {
      const fs::path file = from / "manifest";
      std::ifstream  in(file);
      std::string    line;
      if (!in || !std::getline(in, line))
        refuse(file, "empty or unreadable");
      if (line != "granular-checkpoint " + std::to_string(checkpoint_version))
        refuse(file, "first line '" + line.substr(0, 60) + "', expected 'granular-checkpoint " +
                       std::to_string(checkpoint_version) + "' (this version reads format " +
                       std::to_string(checkpoint_version) + " only)");
      std::map<std::string, ManifestEntry> entries;
      while (std::getline(in, line))
        {
          std::istringstream words(line);
          std::string        kind, name, size, hash, rest;
          if (!(words >> kind >> name >> size >> hash) || (words >> rest) ||
              (kind != "file" && kind != "caller") || size.find_first_not_of("0123456789") != std::string::npos ||
              hash.size() != 16 || name.find('/') != std::string::npos || name == "manifest")
            refuse(file, "line '" + line.substr(0, 60) + "' is not 'file|caller NAME SIZE CHECKSUM'");
          if (!entries.emplace(name, ManifestEntry{kind == "caller", std::stoull(size), hash}).second)
            refuse(file, "lists " + name + " twice");
        }
      for (const char *needed : {"state", "mesh"})
        if (entries.count(needed) == 0 || entries.at(needed).callers)
          refuse(file, std::string("does not list the file '") + needed + "'");
      return entries;
    }

    /// Every file of the manifest is there, of its size and checksum.
    void check_files(const fs::path &from, const std::map<std::string, ManifestEntry> &entries)
    {
      for (const auto &[name, e] : entries)
        {
          const fs::path f = from / name;
          if (!fs::is_regular_file(f))
            refuse(f, "missing (the manifest lists it)");
          if (fs::file_size(f) != e.size)
            refuse(f, std::to_string(fs::file_size(f)) + " bytes, the manifest says " + std::to_string(e.size) +
                        " (truncated or overwritten)");
        }
      for (const auto &[name, e] : entries)
        if (const std::string sum = checksum(from / name); sum != e.hash)
          refuse(from / name, "checksum " + sum + ", the manifest says " + e.hash +
                                " (the file was changed after it was written)");
    }

    /// The state file: every value a finite number, each required key there.
    std::map<std::string, double> read_state(const fs::path &file, const std::vector<std::string> &required)
    {
      std::ifstream in(file);
      if (!in)
        refuse(file, "cannot be read");
      std::map<std::string, double> values;
      std::string                   line;
      while (std::getline(in, line))
        {
          const auto space = line.rfind(' ');
          if (space == std::string::npos || space == 0)
            refuse(file, "line '" + line.substr(0, 60) + "' is not 'key value'");
          const std::string key = line.substr(0, space), text = line.substr(space + 1);
          errno        = 0;
          char *end    = nullptr;
          const double v = std::strtod(text.c_str(), &end); // reads the hexadecimal floats exactly
          if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
            refuse(file, key + " = '" + text.substr(0, 40) + "' is not a finite number");
          if (!values.emplace(key, v).second)
            refuse(file, "the entry '" + key + "' appears twice");
        }
      for (const std::string &key : required)
        if (values.count(key) == 0)
          refuse(file, "lacks the entry '" + key + "'");
      return values;
    }
  } // namespace

  fs::path complete(const fs::path &dir)
  {
    for (const char *name : {"checkpoint", "checkpoint.old"})
      if (fs::exists(dir / name / "manifest"))
        return dir / name;
    return {};
  }

  bool whole(const std::map<std::string, double> &state, const std::string &key, const double lo, const double hi)
  {
    const auto it = state.find(key);
    return it != state.end() && it->second >= lo && it->second <= hi && it->second == std::floor(it->second);
  }

  void write(const fs::path &dir, MPI_Comm comm, const std::function<void(const fs::path &)> &save_mesh,
             const std::map<std::string, double> &state, const std::map<std::string, std::string> &files)
  {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    const bool     root  = rank == 0;
    const fs::path fresh = dir / "checkpoint.new", final = dir / "checkpoint", old = dir / "checkpoint.old";
    if (root)
      {
        fs::remove_all(fresh);
        fs::create_directories(fresh);
      }
    MPI_Barrier(comm);
    save_mesh(fresh);
    MPI_Barrier(comm); // p4est's files are complete before rank 0 sums them

    if (root)
      {
        auto write_file = [&](const std::string &name, const std::string &text) {
          std::ofstream out(fresh / name, std::ios::binary);
          out << text;
          out.close();
          if (!out)
            throw NumericalFailure("checkpoint: writing " + (fresh / name).string() + " failed");
        };
        std::ostringstream state_text;
        state_text << std::hexfloat;
        for (const auto &[key, value] : state)
          state_text << key << " " << value << "\n";
        write_file("state", state_text.str());
        for (const auto &[name, text] : files)
          {
            if (name.empty() || name.find('/') != std::string::npos || name == "manifest" ||
                fs::exists(fresh / name))
              throw InternalError("checkpoint::write: the file name '" + name + "' is taken or not a plain name");
            write_file(name, text);
          }
        // The manifest last: a directory with one is complete.
        std::ostringstream manifest;
        manifest << "granular-checkpoint " << checkpoint_version << "\n";
        for (const auto &entry : fs::directory_iterator(fresh))
          {
            const std::string name = entry.path().filename().string();
            manifest << (files.count(name) ? "caller " : "file ") << name << " " << fs::file_size(entry.path())
                     << " " << checksum(entry.path()) << "\n";
          }
        write_file("manifest", manifest.str());
        if (fs::exists(final))
          {
            fs::remove_all(old);
            fs::rename(final, old);
          }
        fs::rename(fresh, final);
        fs::remove_all(old);
      }
    MPI_Barrier(comm);
  }

  std::map<std::string, double> read(const fs::path &dir, const std::vector<std::string> &required,
                                     const StateCheck &check, std::map<std::string, std::string> *files)
  {
    const fs::path from = complete(dir);
    if (from.empty())
      throw InputError("Resume from checkpoint = true, but " + dir.string() +
                       " holds no complete checkpoint (" + (dir / "checkpoint" / "manifest").string() +
                       (fs::exists(dir / "checkpoint" / "state") ? " is missing: incomplete, or written by a "
                                                                    "version before checksums)" :
                                                                  " not found)"));
    const auto entries = read_manifest(from);
    // The state's values first (the clearest message for an edited one),
    // then sizes and checksums of everything.
    std::map<std::string, double> state = read_state(from / "state", required);
    check(from / "state", state);
    check_files(from, entries);
    if (files)
      {
        files->clear();
        for (const auto &[name, e] : entries)
          if (e.callers)
            {
              std::ifstream      in(from / name, std::ios::binary);
              std::ostringstream text;
              text << in.rdbuf();
              (*files)[name] = text.str();
            }
      }
    return state;
  }
} // namespace granular::continuum::checkpoint
