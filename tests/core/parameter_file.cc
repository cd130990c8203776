// core: parameter files, overrides and the messages users see.
#include <granular/core/errors.h>
#include <granular/core/parameter_file.h>

#include "test_parameters.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

using namespace granular;
namespace fs = std::filesystem;
using granular::testing::declare_test_parameters;
using granular::testing::parse_message;

namespace
{
  fs::path write(const std::string &name, const std::string &text)
  {
    const fs::path p = fs::temp_directory_path() / name;
    std::ofstream(p) << text;
    return p;
  }
} // namespace

TEST_CASE("The scene is found at top level only, overrides win")
{
  const auto f = write("granular-scene.prm", "subsection X\n set Scene = inner\nend\nset Scene = outer # c\n");
  CHECK(find_scene_name(f, {}) == "outer");
  CHECK(find_scene_name(f, {"Scene=other"}) == "other");
  const auto none = write("granular-noscene.prm", "subsection X\n set Scene = inner\nend\n");
  CHECK_THROWS_WITH(find_scene_name(none, {}), Catch::Contains("no top-level 'set Scene"));
}

TEST_CASE("An old spelling (deprecated alias) sets the new entry, warns, and is in no listing")
{
  dealii::ParameterHandler prm;
  prm.enter_subsection("Solver");
  prm.declare_entry("Regularization rate", "1", dealii::Patterns::Double(0, 10), "[1/s] test entry");
  prm.declare_alias("Regularization rate", "Regularisation rate", true);
  prm.leave_subsection();
  std::ostringstream err;
  std::streambuf    *cerr_buffer = std::cerr.rdbuf(err.rdbuf());
  apply_override(prm, "Solver/Regularisation rate=2");
  std::cerr.rdbuf(cerr_buffer);
  CHECK_THAT(err.str(), Catch::Contains("--set 'Solver/Regularisation rate=2': 'Regularisation rate' is the old "
                                        "name of 'Regularization rate'"));
  prm.enter_subsection("Solver");
  CHECK(prm.get_double("Regularization rate") == 2);
  prm.leave_subsection();
  CHECK_THROWS_AS(apply_override(prm, "Solver/Regularisation rate=20"), InputError); // the new entry's range
  // A new spelling prints nothing.
  err.str("");
  cerr_buffer = std::cerr.rdbuf(err.rdbuf());
  apply_override(prm, "Solver/Regularization rate=3");
  std::cerr.rdbuf(cerr_buffer);
  CHECK(err.str().empty());
  CHECK_THAT(parameters_as_json(prm), Catch::Contains("\"Regularization rate\": \"3\"") &&
                                        !Catch::Contains("Regularisation"));
  CHECK_THAT(parameters_as_listing(prm), Catch::Contains("set Regularization rate = 1") &&
                                           !Catch::Contains("Regularisation") &&
                                           !Catch::Contains("subsection Regularisation"));
  CHECK_THAT(parameters_as_markdown(prm, "test", "test"), !Catch::Contains("Regularisation"));
}

TEST_CASE("Overrides are checked against declarations and patterns")
{
  dealii::ParameterHandler prm;
  declare_test_parameters(prm);
  apply_override(prm, "Media/Solid fraction = 0.55");
  prm.enter_subsection("Media");
  CHECK(prm.get_double("Solid fraction") == 0.55);
  prm.leave_subsection();
  CHECK_THROWS_AS(apply_override(prm, "Media/Solid fraction=1.5"), InputError);
  CHECK_THROWS_WITH(apply_override(prm, "Media/Solid fractoin=0.5"), Catch::Contains("Solid fractoin"));
  CHECK_THROWS_WITH(apply_override(prm, "no equals sign"), Catch::Contains("Section/Entry=value"));
  // a failed override leaves the handler at top level
  prm.set("Scene", "x");
  CHECK(prm.get("Scene") == "x");
}

TEST_CASE("Parse errors name the file and line, without deal.II boilerplate")
{
  dealii::ParameterHandler prm;
  declare_test_parameters(prm);
  const auto f = write("granular-bad.prm", "set Scene = s\nsubsection Media\n  set Solid fraction = 2\nend\n");
  try
    {
      parse_parameter_file(prm, f, {});
      FAIL("no error");
    }
  catch (const InputError &e)
    {
      const std::string msg = e.what();
      // deal.II's form: "Line <3> of file <.../granular-bad.prm>: The entry value 2 ..."
      CHECK_THAT(msg, Catch::Contains("Line <3> of file <") && Catch::Contains("granular-bad.prm>"));
      CHECK_THAT(msg, Catch::Contains("The entry value 2 for the entry named Solid fraction"));
      CHECK_THAT(msg, !Catch::Contains("Stacktrace"));
      CHECK_THAT(msg, !Catch::Contains("An error occurred in line"));
    }
}

TEST_CASE("Included fragments are found next to the including file")
{
  const fs::path dir = fs::temp_directory_path() / "granular-include";
  fs::create_directories(dir);
  std::ofstream(dir / "fragment.prm") << "subsection Media\n  set Solid fraction = 0.58\nend\n";
  std::ofstream(dir / "main.prm") << "set Scene = s\ninclude fragment.prm\n";
  dealii::ParameterHandler prm;
  declare_test_parameters(prm);
  parse_parameter_file(prm, dir / "main.prm", {});
  prm.enter_subsection("Media");
  CHECK(prm.get_double("Solid fraction") == 0.58);
  prm.leave_subsection();
}

namespace
{
  fs::path fresh_directory(const std::string &name) { return granular::testing::scratch_directory("nested-" + name); }

  void put(const fs::path &file, const std::string &text)
  {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }

  std::string media_entry(dealii::ParameterHandler &prm, const std::string &entry)
  {
    prm.enter_subsection("Media");
    const std::string value = prm.get(entry);
    prm.leave_subsection();
    return value;
  }
} // namespace

TEST_CASE("A relative include is taken from the directory of the file that holds it, at every depth")
{
  // top/main.prm -> media/solid.prm -> ../labels/label.prm -> gravity.prm
  // (next to label.prm). Decoys of the same names next to main.prm and in
  // the working directory must not be read.
  const fs::path dir = fresh_directory("depth");
  put(dir / "top" / "main.prm", "set Scene = s\ninclude media/solid.prm\n");
  put(dir / "top" / "media" / "solid.prm",
      "subsection Media\n  set Solid fraction = 0.55\nend\ninclude ../labels/label.prm\n");
  put(dir / "top" / "labels" / "label.prm", "subsection Media\n  set Label = sand\n  include gravity.prm\nend\n");
  put(dir / "top" / "labels" / "gravity.prm", "set Gravity = 0, 0, -1\n");
  put(dir / "top" / "gravity.prm", "set Gravity = 0, 0, -2\n");
  put(dir / "labels" / "label.prm", "subsection Media\n  set Label = decoy\nend\n");
  const fs::path cwd = fs::current_path();
  dealii::ParameterHandler prm;
  CHECK(parse_message(prm, dir / "top" / "main.prm").empty());
  CHECK(media_entry(prm, "Solid fraction") == "0.55");
  CHECK(media_entry(prm, "Label") == "sand");
  CHECK(media_entry(prm, "Gravity") == "0, 0, -1");
  CHECK(fs::current_path() == cwd);
}

TEST_CASE("A file an entry names is found next to the included file that sets it; --set falls back to the top level")
{
  // main.prm includes media/solid.prm, which names table.csv: the table next
  // to the fragment is the one meant, not a decoy next to main.prm.
  const fs::path dir = fresh_directory("entry-file");
  put(dir / "main.prm", "set Scene = s\ninclude media/solid.prm\n");
  put(dir / "media" / "solid.prm", "subsection Media\n  set Label = table.csv\nend\n");
  put(dir / "media" / "table.csv", "x\n");
  put(dir / "table.csv", "decoy\n");
  dealii::ParameterHandler prm;
  REQUIRE(parse_message(prm, dir / "main.prm").empty());
  CHECK(input_file_path(media_entry(prm, "Label"), "Media/Label") == dir / "media" / "table.csv");

  // The same value given with --set is the command line's: from the
  // top-level file's directory.
  apply_override(prm, "Media/Label=table.csv");
  CHECK(input_file_path(media_entry(prm, "Label"), "Media/Label") == dir / "table.csv");

  // Without a file next to the fragment the message names that directory.
  put(dir / "media" / "solid.prm", "subsection Media\n  set Label = missing.csv\nend\n");
  dealii::ParameterHandler prm_missing;
  REQUIRE(parse_message(prm_missing, dir / "main.prm").empty());
  try
    {
      input_file_path(media_entry(prm_missing, "Label"), "Media/Label");
      FAIL("a missing file was accepted");
    }
  catch (const InputError &e)
    {
      CHECK_THAT(std::string(e.what()), Catch::Contains("Media/Label") && Catch::Contains("missing.csv") &&
                                          Catch::Contains((dir / "media").string()));
    }
}

TEST_CASE("A value refused after parsing names the included file that set it")
{
  // 1e-310 passes deal.II's Double(0, 1) and is refused by
  // check_parameter_values (below the smallest normal double).
  const fs::path dir = fresh_directory("value-origin");
  put(dir / "main.prm", "set Scene = s\ninclude media/solid.prm\n");
  put(dir / "media" / "solid.prm", "subsection Media\n  set Solid fraction = 1e-310\nend\n");
  dealii::ParameterHandler prm;
  CHECK_THAT(parse_message(prm, dir / "main.prm"),
             Catch::StartsWith((dir / "media" / "solid.prm").string() + ": Media/Solid fraction = '1e-310'"));
  // Set in the top-level file, the top-level file is named.
  put(dir / "top.prm", "set Scene = s\nsubsection Media\n  set Solid fraction = 1e-310\nend\n");
  dealii::ParameterHandler prm_top;
  CHECK_THAT(parse_message(prm_top, dir / "top.prm"),
             Catch::StartsWith((dir / "top.prm").string() + ": Media/Solid fraction = '1e-310'"));
}

TEST_CASE("A file included by relative path from a file given by relative path is found")
{
  const fs::path dir = fresh_directory("relative");
  put(dir / "a" / "main.prm", "set Scene = s\ninclude ../b/fragment.prm\n");
  put(dir / "b" / "fragment.prm", "include next.prm\n");
  put(dir / "b" / "next.prm", "subsection Media\n  set Label = next to the fragment\nend\n");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  dealii::ParameterHandler prm;
  const std::string        message = parse_message(prm, "a/main.prm");
  fs::current_path(cwd);
  CHECK(message.empty());
  CHECK(media_entry(prm, "Label") == "next to the fragment");
}

TEST_CASE("An error in an included file names that file and its line")
{
  const fs::path dir = fresh_directory("error");
  put(dir / "main.prm", "set Scene = s\n\ninclude media/solid.prm\n");
  put(dir / "media" / "solid.prm", "include value.prm\n");
  put(dir / "media" / "value.prm", "# a fragment\nsubsection Media\n  set Solid fraction = 2\nend\n");
  dealii::ParameterHandler prm;
  const std::string        nested = parse_message(prm, dir / "main.prm");
  CHECK_THAT(nested, Catch::Contains("Line <3> of file <" + (dir / "media" / "value.prm").string() + ">") &&
                       Catch::Contains("The entry value 2 for the entry named Solid fraction"));

  // A line of the including file after the include keeps its own number.
  put(dir / "after.prm", "set Scene = s\ninclude media/solid.prm\nsubsection Media\n  set Solid fractoin = 0.5\nend\n");
  put(dir / "media" / "value.prm", "subsection Media\n  set Solid fraction = 0.5\nend\n");
  dealii::ParameterHandler prm_after;
  CHECK_THAT(parse_message(prm_after, dir / "after.prm"),
             Catch::Contains("Line <4> of file <" + (dir / "after.prm").string() + ">") &&
               Catch::Contains("Solid fractoin"));

  // An unknown subsection (deal.II's message lacks the '>' after the file).
  put(dir / "media" / "value.prm", "\nsubsection Medai\nend\n");
  dealii::ParameterHandler prm_section;
  CHECK_THAT(parse_message(prm_section, dir / "main.prm"),
             Catch::Contains("Line <2> of file <" + (dir / "media" / "value.prm").string()) &&
               Catch::Contains("no such subsection"));
}

TEST_CASE("An included file must close the subsections it opens, and only those")
{
  const fs::path dir = fresh_directory("balance");
  put(dir / "main.prm", "set Scene = s\nsubsection Media\n  include open.prm\n  set Label = x\nend\n");
  put(dir / "open.prm", "set Solid fraction = 0.5\nsubsection Nested \\\n  name\n");
  dealii::ParameterHandler prm_open;
  CHECK_THAT(parse_message(prm_open, dir / "main.prm"),
             Catch::Contains((dir / "open.prm").string() + " line 3: 'subsection Nested name' is not closed"));

  put(dir / "main.prm", "set Scene = s\nsubsection Media\n  include close.prm\nset Label = x\n");
  put(dir / "close.prm", "set Solid fraction = 0.5\nend # leaves Media\n");
  dealii::ParameterHandler prm_close;
  CHECK_THAT(parse_message(prm_close, dir / "main.prm"),
             Catch::Contains((dir / "close.prm").string() + " line 2: 'end' closes a subsection this included "
                                                             "file did not open"));
}

TEST_CASE("A continuation open at the end of an included file ends with that file")
{
  const fs::path dir = fresh_directory("continuation");
  put(dir / "main.prm", "set Scene = s\ninclude fragment.prm\nsubsection Media\n  set Solid fraction = 0.5\nend\n");
  put(dir / "fragment.prm", "set Output directory = out \\");
  dealii::ParameterHandler prm;
  CHECK(parse_message(prm, dir / "main.prm").empty());
  CHECK(prm.get("Output directory") == "out");
  CHECK(media_entry(prm, "Solid fraction") == "0.5");
}

TEST_CASE("An include cycle through other directories is refused, naming the include line")
{
  const fs::path dir = fresh_directory("cycle");
  put(dir / "main.prm", "set Scene = s\ninclude sub/a.prm\n");
  put(dir / "sub" / "a.prm", "# fragment\n\ninclude ../main.prm\n");
  dealii::ParameterHandler prm;
  CHECK_THAT(parse_message(prm, dir / "main.prm"),
             Catch::Contains((dir / "sub" / "a.prm").string() + " line 3: include '../main.prm'") &&
               Catch::Contains("main.prm -> a.prm -> main.prm"));
}

TEST_CASE("More includes than max_includes in all are refused")
{
  const fs::path dir = fresh_directory("count");
  put(dir / "fragment.prm", "# empty\n");
  std::string text = "set Scene = s\n";
  for (int i = 0; i <= max_includes; ++i)
    text += "include fragment.prm\n";
  put(dir / "main.prm", text);
  dealii::ParameterHandler prm;
  CHECK_THAT(parse_message(prm, dir / "main.prm"),
             Catch::Contains("main.prm line " + std::to_string(max_includes + 2)) &&
               Catch::Contains("more than " + std::to_string(max_includes) + " includes"));
}

TEST_CASE("A file whose includes put in place exceed max_expanded_parameter_bytes is refused")
{
  const fs::path dir = fresh_directory("expanded");
  {
    std::ofstream      out(dir / "large.prm");
    const std::string  comment = "#" + std::string(1022, 'x') + "\n";
    for (std::uintmax_t n = 0; n + comment.size() <= max_parameter_file_bytes; n += comment.size())
      out << comment;
  }
  std::string text = "set Scene = s\n";
  for (std::uintmax_t n = 0; n <= max_expanded_parameter_bytes / max_parameter_file_bytes; ++n)
    text += "include large.prm\n";
  put(dir / "main.prm", text);
  dealii::ParameterHandler prm;
  CHECK_THAT(parse_message(prm, dir / "main.prm"),
             Catch::Contains("large.prm line ") && Catch::Contains("larger than 64 MiB"));
}
