#include "driver.h"
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>
#include <granular/core/parameter_file.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/core/version.h>
#include <granular/io/atomic_file.h>
#include <granular/scenes/scene_table.h>

#include <deal.II/base/parameter_handler.h>

#include <chrono>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace granular
{
  namespace
  {
    const char *usage =
      "usage: granular FILE.prm [--set \"Section/Entry=value\"]... [--output DIR] [--check]\n"
      "       granular --print-parameters SCENE [--format prm|json|markdown]\n"
      "       granular --list-scenes | --version | --help\n"
      "\n"
      "Runs the scene named by `set Scene = NAME` in FILE.prm and writes\n"
      "summary.json, CSV series, PNG plots and fields into the output directory.\n"
      "Exit codes: 0 done, 2 bad input (nothing written), 3 numerical failure\n"
      "(diagnostics printed, last good output kept), 1 other errors; 130/143:\n"
      "stopped by SIGINT/SIGTERM (summary.json says \"interrupted\").\n"
      "--check reads and checks FILE.prm (every entry, its range, the output\n"
      "directory) as a run would, says so, and runs and writes nothing.\n";

    struct CommandLine
    {
      std::string                parameter_file;
      std::vector<std::string>   overrides;
      std::optional<std::string> output;
      std::optional<std::string> print_scene;
      std::string                format = "prm";
      bool                       list = false, version = false, help = false;
      bool                       check_only = false;
    };

    CommandLine parse_command_line(int argc, char **argv)
    {
      CommandLine cl;
      auto        value = [&](int &i, const std::string &option) {
        if (i + 1 >= argc)
          throw InputError("option " + option + " needs a value\n" + usage);
        return std::string(argv[++i]);
      };
      for (int i = 1; i < argc; ++i)
        {
          const std::string a = argv[i];
          if (a == "--set")
            cl.overrides.push_back(value(i, a));
          else if (a == "--output")
            cl.output = value(i, a);
          else if (a == "--print-parameters")
            cl.print_scene = value(i, a);
          else if (a == "--format")
            cl.format = value(i, a);
          else if (a == "--check")
            cl.check_only = true;
          else if (a == "--list-scenes")
            cl.list = true;
          else if (a == "--version")
            cl.version = true;
          else if (a == "--help" || a == "-h")
            cl.help = true;
          else if (!a.empty() && a[0] == '-')
            throw InputError("unknown option '" + a + "'\n" + usage);
          else if (cl.parameter_file.empty())
            cl.parameter_file = a;
          else
            throw InputError("more than one parameter file given ('" + cl.parameter_file +
                             "', '" + a + "')");
        }
      if (cl.format != "prm" && cl.format != "json" && cl.format != "markdown")
        throw InputError("--format must be one of prm, json, markdown (got '" + cl.format + "')");
      if (!cl.list && !cl.version && !cl.help && !cl.print_scene && cl.parameter_file.empty())
        throw InputError(std::string("no parameter file given\n") + usage);
      return cl;
    }

    void print_parameters(const CommandLine &cl, std::ostream &out)
    {
      const SceneInfo &info  = find_scene(*cl.print_scene);
      auto             scene = info.create();
      dealii::ParameterHandler prm;
      declare_global_parameters(prm);
      scene->declare_parameters(prm);
      prm.set("Scene", info.name);
      if (cl.format == "markdown")
        out << parameters_as_markdown(prm, info.name, info.description);
      else if (cl.format == "json")
        prm.print_parameters(out, dealii::ParameterHandler::JSON);
      else
        out << parameters_as_listing(prm);
    }

    // Refuses an output directory that cannot be created or written, before
    // anything is written (exit 2, nothing half-done).
    void check_output_directory(const std::filesystem::path &dir)
    {
      namespace fs = std::filesystem;
      if (fs::exists(dir) && !fs::is_directory(dir))
        throw InputError("output directory '" + dir.string() + "' exists and is not a directory");
      fs::path existing = fs::absolute(dir);
      while (!fs::exists(existing) && existing.has_parent_path() && existing != existing.parent_path())
        existing = existing.parent_path();
      if (::access(existing.c_str(), W_OK | X_OK) != 0)
        throw InputError("output directory '" + dir.string() + "' is not writable ('" +
                         existing.string() + "' does not allow writing)");
    }

    // Creates the directory on rank 0 and proves it writable with a probe
    // file; every rank learns the outcome, so a failure is a clean exit 2.
    void create_output_directory(const std::filesystem::path &dir, MPI_Comm comm)
    {
      int         rank = 0, ok = 1;
      std::string why;
      MPI_Comm_rank(comm, &rank);
      if (rank == 0)
        try
          {
            std::filesystem::create_directories(dir);
            io::write_file_atomically(dir / ".granular-write-probe", "");
            std::filesystem::remove(dir / ".granular-write-probe");
          }
        catch (const std::exception &e)
          {
            ok  = 0;
            why = e.what();
          }
      MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
      if (!ok)
        throw InputError("output directory '" + dir.string() + "' is not writable (" + why + ")");
    }

    // The outermost directory create_output_directory(dir) will create, or
    // an empty path if `dir` exists already.
    std::filesystem::path first_created(const std::filesystem::path &dir)
    {
      namespace fs = std::filesystem;
      fs::path p = fs::absolute(dir), created;
      while (!fs::exists(p) && p != p.parent_path())
        {
          created = p;
          p       = p.parent_path();
        }
      return created;
    }

    void write_summary(const RunContext &ctx, const std::string &scene, const std::string &status,
                       const std::string &message, const dealii::ParameterHandler &prm,
                       double wall_time, io::Json figures)
    {
      io::Json s = io::Json::object();
      s["scene"]          = scene;
      s["status"]         = status;
      if (!message.empty())
        s["message"] = message;
      s["granular_version"] = version_string();
      s["git_revision"]     = git_revision();
      s["wall_time_s"]      = wall_time;
      s["mpi_ranks"]        = ctx.n_ranks();
      s["key_figures"]      = std::move(figures);
      s["parameters"]       = io::Json::parse(parameters_as_json(prm));
      io::write_file_atomically(ctx.path("summary.json"), s.dump());
    }

    int run_scene(const CommandLine &cl, MPI_Comm comm)
    {
      const auto       start = std::chrono::steady_clock::now();
      const std::filesystem::path file(cl.parameter_file);
      const std::string scene_name = find_scene_name(file, cl.overrides);
      const SceneInfo  *info       = nullptr;
      try
        {
          info = &find_scene(scene_name);
        }
      catch (const InputError &e)
        {
          throw InputError(file.string() + ": " + e.what());
        }
      auto scene = info->create();

      dealii::ParameterHandler prm;
      declare_global_parameters(prm);
      scene->declare_parameters(prm);
      parse_parameter_file(prm, file, cl.overrides);
      if (prm.get("Scene") != scene_name) // set again in an included file
        throw InputError(file.string() + ": 'set Scene = " + prm.get("Scene") +
                         "' (from an included file) after 'set Scene = " + scene_name +
                         "'; a file runs one scene, keep one of the lines");
      scene->parse_parameters(prm);

      std::filesystem::path out = cl.output ? *cl.output : prm.get("Output directory");
      if (out.empty())
        out = std::filesystem::path("output") / scene_name;
      check_output_directory(out);
      if (cl.check_only)
        {
          int rank = 0;
          MPI_Comm_rank(comm, &rank);
          if (rank == 0)
            std::cout << file.string() << ": scene " << scene_name
                      << ", parameters valid; output would go to " << out.string() << std::endl;
          return exit_success;
        }

      const std::filesystem::path created = first_created(out);
      create_output_directory(out, comm);
      RunContext ctx(comm, out);
      ctx.log() << "granular " << version_string() << " (" << git_revision() << "): scene "
                << scene_name << ", output in " << out.string() << std::endl;

      auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      };
      const auto stopped_by = [&](const Interrupted &e) {
        return std::string("stopped by ") + e.signal_name() + " after " + std::to_string(elapsed()) + " s";
      };
      install_interrupt_handlers(comm);
      // The summary as soon as the ranks agree to stop, before the scene
      // writes its last output (which may take longer than mpirun waits
      // before it kills the ranks); written again below once it has.
      on_agreed_interrupt([&](int signal_number) {
        if (ctx.is_root())
          write_summary(ctx, scene_name, "interrupted",
                        stopped_by(Interrupted(signal_number)) + "; writing the last output", prm, elapsed(),
                        ctx.summary());
      });
      struct ForgetHook // it refers to this function's locals
      {
        ~ForgetHook() { on_agreed_interrupt(nullptr); }
      } forget_hook;
      try
        {
          scene->run(ctx);
        }
      catch (const InputError &)
        {
          // A check the scene could make only while running is bad input
          // all the same: nothing may remain of the run. A directory that
          // existed before (a resumed run's) is left alone.
          if (ctx.is_root() && !created.empty())
            {
              std::error_code ec;
              std::filesystem::remove_all(created, ec);
            }
          throw;
        }
      catch (const NumericalFailure &e)
        {
          if (ctx.is_root())
            write_summary(ctx, scene_name, "numerical_failure", e.what(), prm, elapsed(),
                          ctx.summary());
          throw;
        }
      catch (const Interrupted &e)
        {
          const std::string why = stopped_by(e);
          if (ctx.is_root())
            {
              write_summary(ctx, scene_name, "interrupted", why, prm, elapsed(), ctx.summary());
              std::cerr << "granular: " << why << "; " << ctx.path("summary.json").string()
                        << " says \"interrupted\", output written so far is kept" << std::endl;
            }
          return exit_interrupted_base + e.signal_number();
        }
      if (ctx.is_root())
        write_summary(ctx, scene_name, "ok", "", prm, elapsed(), ctx.summary());
      ctx.log() << "done in " << elapsed() << " s; results: " << ctx.path("summary.json").string()
                << std::endl;
      return exit_success;
    }
  } // namespace

  int run_granular(int argc, char **argv)
  {
    MPI_Comm comm = MPI_COMM_WORLD;
    int      rank = 0;
    MPI_Comm_rank(comm, &rank);
    // Log lines reach a file or a pipe as they are written, not when the
    // run ends: a user watching `tail -f` of a long run sees where it is.
    std::cout << std::unitbuf;
    std::ostream &err = std::cerr;
    try
      {
        const CommandLine cl = parse_command_line(argc, argv);
        if (cl.help)
          {
            if (rank == 0)
              std::cout << usage;
            return exit_success;
          }
        if (cl.version)
          {
            if (rank == 0)
              std::cout << "granular " << version_string() << " (git " << git_revision() << ")\n";
            return exit_success;
          }
        if (cl.list)
          {
            if (rank == 0)
              for (const auto &row : scene_table())
                std::cout << row.name << "\t" << row.description << "\n";
            return exit_success;
          }
        if (cl.print_scene)
          {
            if (rank == 0)
              print_parameters(cl, std::cout);
            return exit_success;
          }
        return run_scene(cl, comm);
      }
    catch (const InputError &e)
      {
        if (rank == 0)
          err << "granular: error: " << long_values_cut(e.what()) << std::endl;
        return exit_bad_input;
      }
    catch (const NumericalFailure &e)
      {
        if (rank == 0)
          err << "granular: numerical failure: " << long_values_cut(e.what())
              << "\n(output written so far is kept)" << std::endl;
        return exit_numerical_failure;
      }
    catch (const InternalError &e)
      {
        if (rank == 0)
          err << "granular: internal error (a bug in granular, not a fault of the input; please "
                 "report it): "
              << e.what() << std::endl;
        return exit_other_error;
      }
    catch (const std::exception &e)
      {
        if (rank == 0)
          err << "granular: unexpected error: " << clean_exception_message(e) << std::endl;
        return exit_other_error;
      }
  }
} // namespace granular
