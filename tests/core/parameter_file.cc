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
