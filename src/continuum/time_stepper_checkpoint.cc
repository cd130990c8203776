// TimeStepper: checkpoint and restart.
//
// Layout of <dir>/checkpoint:
//   mesh, mesh.info, mesh_fixed.data   p4est forest + attached vectors
//                                      (Triangulation::save with
//                                      SolutionTransfer: u^n, then u^{n−1})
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
// (a truncated, emptied or overwritten file), every state value.
#include "time_stepper_data.h"

#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/solution_transfer.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    namespace fs = std::filesystem;

    constexpr int checkpoint_version = 1;

    const char *const state_keys[] = {"time", "time_step", "previous_step", "step_number", "pressure_known",
                                      "n_dofs", "scheme"};

    [[noreturn]] void refuse(const fs::path &file, const std::string &why)
    {
      throw InputError("Resume from checkpoint: " + file.string() + ": " + why +
                       " (the checkpoint is damaged or not granular's; remove it to start afresh)");
    }

    /// FNV-1a 64 of the file's bytes, as 16 hex digits.
    std::string checksum(const fs::path &file)
    {
      std::ifstream in(file, std::ios::binary);
      if (!in)
        refuse(file, "cannot be read");
      std::uint64_t h = 14695981039346656037ull;
      char          buffer[1 << 16];
      while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
        {
          for (std::streamsize i = 0; i < in.gcount(); ++i)
            h = (h ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ull;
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

    /// The state file, every value a finite number and each stepper entry
    /// in its range.
    std::map<std::string, double> read_state(const fs::path &file)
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
      for (const char *key : state_keys)
        if (values.count(key) == 0)
          refuse(file, std::string("lacks the entry '") + key + "'");
      auto require = [&](const char *key, bool ok, const std::string &range) {
        if (!ok)
          refuse(file, std::string(key) + " = " + std::to_string(values.at(key)) + " is outside " + range);
      };
      auto whole = [&](const char *key, double lo, double hi) {
        const double v = values.at(key);
        return v >= lo && v <= hi && v == std::floor(v);
      };
      require("time", values.at("time") >= 0, "[0, inf) s");
      require("time_step", values.at("time_step") > 0, "(0, inf) s");
      require("previous_step", values.at("previous_step") >= 0, "[0, inf) s");
      require("step_number", whole("step_number", 0, 4e9), "the whole numbers 0..4e9");
      require("pressure_known", whole("pressure_known", 0, 1), "{0, 1}");
      require("n_dofs", whole("n_dofs", 1, 1e15), "the whole numbers >= 1");
      require("scheme", whole("scheme", 0, 1), "{0 (bdf1), 1 (bdf2)}");
      return values;
    }

    /// The newest complete checkpoint directory, or empty.
    fs::path complete_checkpoint(const fs::path &dir)
    {
      for (const char *name : {"checkpoint", "checkpoint.old"})
        if (fs::exists(dir / name / "manifest"))
          return dir / name;
      return {};
    }
  } // namespace

  template <int dim>
  std::map<std::string, double> TimeStepper<dim>::read_checkpoint(const std::filesystem::path        &dir,
                                                                  std::map<std::string, std::string> *files)
  {
    const fs::path from = complete_checkpoint(dir);
    if (from.empty())
      throw InputError("Resume from checkpoint = true, but " + dir.string() +
                       " holds no complete checkpoint (" + (dir / "checkpoint" / "manifest").string() +
                       (fs::exists(dir / "checkpoint" / "state") ? " is missing: incomplete, or written by a "
                                                                    "version before checksums)" :
                                                                  " not found)"));
    const auto entries = read_manifest(from);
    // The state's values first (the clearest message for an edited one),
    // then sizes and checksums of everything.
    std::map<std::string, double> state = read_state(from / "state");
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

  template <int dim>
  bool TimeStepper<dim>::has_checkpoint(const std::filesystem::path &dir)
  {
    return !complete_checkpoint(dir).empty();
  }

  template <int dim>
  void TimeStepper<dim>::save_checkpoint(const std::filesystem::path              &dir,
                                         const std::map<std::string, double>      &extra,
                                         const std::map<std::string, std::string> &files) const
  {
    const Data &D    = *d;
    auto       &P    = D.operator_data();
    const bool  root = Utilities::MPI::this_mpi_process(P.comm) == 0;
    const fs::path fresh = dir / "checkpoint.new", final = dir / "checkpoint", old = dir / "checkpoint.old";
    if (root)
      {
        fs::remove_all(fresh);
        fs::create_directories(fresh);
      }
    MPI_Barrier(P.comm);

    parallel::distributed::SolutionTransfer<dim, typename Data::BlockVector> transfer(P.dof_handler);
    transfer.prepare_for_serialization(std::vector<const typename Data::BlockVector *>{&D.current, &D.previous});
    P.triangulation.save((fresh / "mesh").string());
    MPI_Barrier(P.comm); // p4est's files are complete before rank 0 sums them

    if (root)
      {
        auto write = [&](const std::string &name, const std::string &text) {
          std::ofstream out(fresh / name, std::ios::binary);
          out << text;
          out.close();
          if (!out)
            throw NumericalFailure("checkpoint: writing " + (fresh / name).string() + " failed");
        };
        std::ostringstream state;
        state << std::hexfloat;
        state << "time " << D.time << "\n"
              << "time_step " << D.time_step << "\n"
              << "previous_step " << D.previous_step << "\n"
              << "step_number " << double(D.step_number) << "\n"
              << "pressure_known " << double(D.pressure_known) << "\n"
              << "n_dofs " << double(P.dof_handler.n_dofs()) << "\n"
              << "scheme " << double(D.settings.scheme == TimeScheme::bdf2) << "\n";
        for (const auto &[key, value] : extra)
          state << key << " " << value << "\n";
        write("state", state.str());
        for (const auto &[name, text] : files)
          {
            if (name.empty() || name.find('/') != std::string::npos || name == "manifest" ||
                fs::exists(fresh / name))
              throw InternalError("TimeStepper::save_checkpoint: the file name '" + name +
                                  "' is taken or not a plain name");
            write(name, text);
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
        write("manifest", manifest.str());
        if (fs::exists(final))
          {
            fs::remove_all(old);
            fs::rename(final, old);
          }
        fs::rename(fresh, final);
        fs::remove_all(old);
      }
    MPI_Barrier(P.comm);
  }

  template <int dim>
  std::map<std::string, double> TimeStepper<dim>::load_checkpoint(const std::filesystem::path        &dir,
                                                                  std::map<std::string, std::string> *files)
  {
    Data                         &D     = *d;
    auto                         &P     = D.operator_data();
    std::map<std::string, double> state = read_checkpoint(dir, files);
    const fs::path                from  = complete_checkpoint(dir);
    if (state.at("scheme") != double(D.settings.scheme == TimeScheme::bdf2))
      throw InputError("Resume from checkpoint: " + (from / "state").string() +
                       " was written with another Time stepping/Scheme");

    // The coarse mesh and its periodicity as at the start, then p4est
    // restores the refinement from the file.
    P.triangulation.clear();
    P.make_grid(false);
    P.triangulation.load((from / "mesh").string());
    P.setup_dofs();
    if (double(P.dof_handler.n_dofs()) != state.at("n_dofs"))
      throw InputError("Resume from checkpoint: " + (from / "state").string() + " has " +
                       std::to_string(state.at("n_dofs")) +
                       " DoFs, this set-up " + std::to_string(P.dof_handler.n_dofs()) +
                       " (different geometry or refinement)");

    D.reinit_vectors();
    typename Data::BlockVector current(P.owned_partitioning, P.comm), previous(P.owned_partitioning, P.comm);
    std::vector<typename Data::BlockVector *> vectors{&current, &previous};
    parallel::distributed::SolutionTransfer<dim, typename Data::BlockVector> transfer(P.dof_handler);
    transfer.deserialize(vectors);
    D.current  = current;
    D.previous = previous;
    P.solution = current;

    D.time           = state.at("time");
    D.time_step      = state.at("time_step");
    D.previous_step  = state.at("previous_step");
    D.step_number    = static_cast<unsigned int>(state.at("step_number"));
    D.pressure_known = state.at("pressure_known") != 0;
    D.started        = true;
    for (const char *key : state_keys)
      state.erase(key);
    return state;
  }

#define GRANULAR_INSTANTIATE(dim)                                                                  \
  template bool TimeStepper<dim>::has_checkpoint(const std::filesystem::path &);                   \
  template void TimeStepper<dim>::save_checkpoint(const std::filesystem::path &,                   \
                                                  const std::map<std::string, double> &,           \
                                                  const std::map<std::string, std::string> &) const; \
  template std::map<std::string, double> TimeStepper<dim>::load_checkpoint(                         \
    const std::filesystem::path &, std::map<std::string, std::string> *);                          \
  template std::map<std::string, double> TimeStepper<dim>::read_checkpoint(                         \
    const std::filesystem::path &, std::map<std::string, std::string> *);
  GRANULAR_INSTANTIATE(2)
  GRANULAR_INSTANTIATE(3)
#undef GRANULAR_INSTANTIATE
} // namespace granular::continuum
