// core: hostile input (the probe cases of tests/e2e/probe_cases.cmake) ends in an InputError that
// names the argument, file or entry; never in a crash, a hang or a
// conversion error after the checks.
#include <granular/core/errors.h>
#include <granular/core/interrupt.h>
#include <granular/core/parameter_file.h>
#include <granular/core/progress.h>

#include "test_parameters.h"

#include <catch2/catch.hpp>

#include <csignal>
#include <cstdlib>
#include <fstream>

using namespace granular;
namespace fs = std::filesystem;
using granular::testing::declare_test_parameters;

namespace
{
  fs::path scratch(const std::string &name) { return granular::testing::scratch_directory("safety-" + name); }

  fs::path write(const fs::path &p, const std::string &text)
  {
    std::ofstream(p) << text;
    return p;
  }

  // The message of the InputError that parsing `file` throws ("" if none).
  std::string parse_error(const fs::path &file, const std::vector<std::string> &overrides = {})
  {
    dealii::ParameterHandler prm;
    return granular::testing::parse_message(prm, file, overrides);
  }
} // namespace

TEST_CASE("An override without an entry name is refused, naming the argument")
{
  dealii::ParameterHandler prm;
  declare_test_parameters(prm);
  for (const std::string bad : {"=5", "=", "= 5", " =5", "Media/=0.5", "/Solid fraction=0.5", "Media//Solid fraction=1"})
    {
      CAPTURE(bad);
      CHECK_THROWS_WITH(apply_override(prm, bad), Catch::Contains("--set '" + bad + "'"));
      CHECK_THROWS_AS(find_scene_name(write(scratch("override") / "a.prm", "set Scene = s\n"), {bad}), InputError);
    }
  const Assignment a = parse_assignment(" Media / Solid fraction = 0.5 ");
  CHECK(a.sections == std::vector<std::string>{"Media"});
  CHECK(a.entry == "Solid fraction");
  CHECK(a.value == "0.5");
}

TEST_CASE("A file that includes itself, directly or through another, is refused")
{
  const fs::path dir = scratch("include-cycle");
  write(dir / "self.prm", "set Scene = s\ninclude self.prm\n");
  const std::string self = parse_error(dir / "self.prm");
  CHECK_THAT(self, Catch::Contains("self.prm line 2") && Catch::Contains("includes itself"));

  write(dir / "a.prm", "set Scene = s\ninclude b.prm\n");
  write(dir / "b.prm", "# fragment\ninclude a.prm\n");
  const std::string mutual = parse_error(dir / "a.prm");
  CHECK_THAT(mutual, Catch::Contains("b.prm line 2") && Catch::Contains("a.prm -> b.prm -> a.prm"));

  // the same fragment twice is no cycle
  write(dir / "fragment.prm", "subsection Media\n set Solid fraction = 0.5\nend\n");
  write(dir / "twice.prm", "set Scene = s\ninclude fragment.prm\ninclude fragment.prm\n");
  CHECK(parse_error(dir / "twice.prm").empty());
}

TEST_CASE("An include of a directory, a device or a missing file is refused")
{
  const fs::path dir = scratch("include-kind");
  fs::create_directories(dir / "sub");
  write(dir / "dir.prm", "set Scene = s\ninclude sub\n");
  CHECK_THAT(parse_error(dir / "dir.prm"), Catch::Contains("dir.prm line 2") && Catch::Contains("is a directory"));
  write(dir / "dev.prm", "set Scene = s\n\ninclude /dev/zero # endless\n");
  CHECK_THAT(parse_error(dir / "dev.prm"), Catch::Contains("dev.prm line 3") && Catch::Contains("not a regular file"));
  write(dir / "missing.prm", "set Scene = s\ninclude nowhere.prm\n");
  CHECK_THAT(parse_error(dir / "missing.prm"), Catch::Contains("nowhere.prm' does not exist"));
}

TEST_CASE("A parameter file must be a regular file of sensible size")
{
  const fs::path dir = scratch("kind");
  CHECK_THROWS_WITH(find_scene_name(dir, {}), Catch::Contains("is a directory"));
  CHECK_THAT(parse_error(dir), Catch::Contains("is a directory"));
  // /dev/zero never ends: it must be refused before anything reads it
  CHECK_THROWS_WITH(find_scene_name("/dev/zero", {}), Catch::Contains("not a regular file"));
  CHECK_THAT(parse_error("/dev/zero"), Catch::Contains("not a regular file"));
  const fs::path big = dir / "big.prm";
  {
    std::ofstream out(big);
    out << "set Scene = s\n" << std::string(max_parameter_file_bytes, '#') << "\n";
  }
  CHECK_THROWS_WITH(find_scene_name(big, {}), Catch::Contains("big.prm") && Catch::Contains("larger than 4 MiB"));
}

TEST_CASE("Two top-level Scene lines that disagree are refused")
{
  const fs::path dir = scratch("scene");
  const auto     two = write(dir / "two.prm", "set Scene = first\n# another\nset Scene = second # late\n");
  CHECK_THROWS_WITH(find_scene_name(two, {}),
                    Catch::Contains("two.prm line 3") && Catch::Contains("'set Scene = second'") &&
                      Catch::Contains("in line 1"));
  CHECK(find_scene_name(write(dir / "same.prm", "set Scene = s\nset Scene = s\n"), {}) == "s");
  CHECK_THROWS_WITH(find_scene_name(write(dir / "empty.prm", "set Scene = s\nset\tScene =\n"), {}),
                    Catch::Contains("empty.prm line 2"));
  CHECK(find_scene_name(two, {"Scene = a", "Scene=b"}) == "b"); // the last override wins, as when applied
}

TEST_CASE("Values below the smallest normal double are refused, naming the entry")
{
  const fs::path dir = scratch("denormal");
  const auto     file =
    write(dir / "tiny.prm", "set Scene = s\nsubsection Media\n  set Solid fraction = 1e-310\nend\n");
  CHECK_THAT(parse_error(file), Catch::Contains("tiny.prm") && Catch::Contains("Media/Solid fraction = '1e-310'") &&
                                  Catch::Contains("below the range of a double"));
  const auto ok = write(dir / "ok.prm", "set Scene = s\n");
  CHECK(parse_error(ok).empty());
  CHECK_THAT(parse_error(ok, {"Media/Solid fraction=2e-320"}),
             Catch::Contains("--set 'Media/Solid fraction=2e-320'") && Catch::Contains("Media/Solid fraction"));
  CHECK_THAT(parse_error(ok, {"Media/Gravity=0, 0, -1e-311"}), Catch::Contains("Media/Gravity"));
  // a number-only value of a free-text entry is converted by someone too
  CHECK_THAT(parse_error(ok, {"Media/Label=1e-400"}), Catch::Contains("Media/Label"));
  CHECK(parse_error(ok, {"Media/Label=glass-1e-400"}).empty());
  CHECK(parse_error(ok, {"Media/Solid fraction=2.3e-308", "Media/Gravity=0, 0, 0"}).empty());
  // deal.II skips the pattern check of a value with '{'
  const auto brace = write(dir / "brace.prm", "set Scene = s\nsubsection Media\n  set Solid fraction = {0.5\nend\n");
  CHECK_THAT(parse_error(brace), Catch::Contains("Media/Solid fraction") && Catch::Contains("'{'"));
}

TEST_CASE("A number of 100,000 characters is refused, the message quoting 40 of them")
{
  // Was a stack overflow (exit 139) in std::regex from ~30,000 characters on.
  const fs::path    dir  = scratch("long-number");
  const std::string long_number = "0." + std::string(100000, '2');
  const auto file = write(dir / "long.prm", "set Scene = s\nsubsection Media\n  set Solid fraction = " + long_number + "\nend\n");
  const std::string shown = "'0." + std::string(38, '2') + "\u2026 (100002 characters)'";
  CHECK_THAT(parse_error(file), Catch::Contains("Media/Solid fraction = " + shown) && Catch::Contains("too long"));
  const auto ok = write(dir / "ok.prm", "set Scene = s\n");
  const std::string over = parse_error(ok, {"Media/Gravity=0, 0, " + long_number});
  CHECK_THAT(over, Catch::Contains("--set 'Media/Gravity=0, 0, 0.222") && Catch::Contains("(100008 characters)"));
  CHECK(over.size() < 1000);
  CHECK_THAT(parse_error(ok, {"Media/Label=" + long_number}), Catch::Contains("too long"));
  CHECK(parse_error(ok, {"Media/Solid fraction=0." + std::string(98, '2')}).empty());
  // A value deal.II refuses is quoted cut as well.
  CHECK(parse_error(ok, {"Media/Solid fraction=" + std::string(100000, 'x')}).size() < 1000);
  CHECK(value_for_message("short") == "short");
  CHECK(long_values_cut("a " + std::string(500, 'b') + " c") == "a " + std::string(40, 'b') + "\u2026 (500 characters) c");
}

TEST_CASE("A stop request ends a loop at its next progress update, on every rank")
{
  clear_interrupt();
  Progress quiet("loop", 10, false);
  CHECK_NOTHROW(quiet.update(1));
  request_interrupt(SIGTERM);
  try
    {
      quiet.update(2);
      FAIL("no Interrupted thrown");
    }
  catch (const Interrupted &e)
    {
      CHECK(e.signal_number() == SIGTERM);
      CHECK(std::string(e.signal_name()) == "SIGTERM");
    }
  clear_interrupt();
  CHECK_NOTHROW(quiet.update(3));
}

TEST_CASE("The first SIGINT or SIGTERM only sets the flag")
{
  install_interrupt_handlers();
  CHECK(!interrupt_requested());
  std::raise(SIGINT); // the process survives
  CHECK(interrupt_signal() == SIGINT);
  CHECK_THROWS_AS(throw_if_interrupted(), Interrupted);
  remove_interrupt_handlers();
  clear_interrupt();
}

TEST_CASE("A rank started by mpirun keeps the first signal and survives a second one")
{
  // mpirun passes a batch system's SIGTERM on to ranks that got it
  // themselves, and ends the ranks itself when it gives up (README.md).
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  install_interrupt_handlers();
  std::raise(SIGINT);
  std::raise(SIGTERM); // one process alone would end here
  CHECK(interrupt_signal() == SIGINT);
  // Without ranks to agree with, the agreed signal is this process's.
  CHECK(agreed_interrupt_signal() == SIGINT);
  CHECK_THROWS_AS(throw_if_any_rank_interrupted(), Interrupted);
  remove_interrupt_handlers();
  clear_interrupt();
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  CHECK(agreed_interrupt_signal() == 0);
  CHECK_NOTHROW(throw_if_any_rank_interrupted());
}

TEST_CASE("Durations too long for an int still format")
{
  CHECK(format_duration(12.34) == "12.3s");
  CHECK(format_duration(185) == "3m05s");
  CHECK(format_duration(3720) == "1h02m");
  CHECK(format_duration(3e9) == "833333h20m"); // int(s) would overflow here
  CHECK(format_duration(1e300) == ">999999h");
  CHECK(format_duration(-1) == "?");
}
