// The small parameter set the core tests parse: the global entries and a
// "Media" section with a bounded double, a list of doubles and free text;
// and the scratch directories and parse helpers the tests share.
#ifndef granular_tests_core_test_parameters_h
#define granular_tests_core_test_parameters_h

#include <granular/core/errors.h>
#include <granular/core/parameter_file.h>

#include <filesystem>
#include <string>
#include <vector>

namespace granular::testing
{
  inline void declare_test_parameters(dealii::ParameterHandler &prm)
  {
    declare_global_parameters(prm);
    prm.enter_subsection("Media");
    prm.declare_entry("Solid fraction", "0.6", dealii::Patterns::Double(0, 1), "[-] phi");
    prm.declare_entry("Gravity", "0, 0, -9.81", dealii::Patterns::List(dealii::Patterns::Double(), 3, 3), "[m/s^2] g");
    prm.declare_entry("Label", "glass", dealii::Patterns::Anything(), "[-] a name");
    prm.leave_subsection();
  }

  /// A fresh, empty directory granular-<name> for one test case's files.
  inline std::filesystem::path scratch_directory(const std::string &name)
  {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("granular-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
  }

  /// The message of the InputError that parsing `file` into `prm` (with
  /// the test declarations) throws, "" if none; `prm` keeps what was read.
  inline std::string parse_message(dealii::ParameterHandler &prm, const std::filesystem::path &file,
                                   const std::vector<std::string> &overrides = {})
  {
    declare_test_parameters(prm);
    try
      {
        parse_parameter_file(prm, file, overrides);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace granular::testing

#endif
