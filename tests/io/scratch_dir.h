#ifndef granular_tests_io_scratch_dir_h
#define granular_tests_io_scratch_dir_h

// A fresh, empty directory under the system's temporary folder for one io
// test case's files.
#include <filesystem>
#include <string>

namespace granular::testing
{
  inline std::filesystem::path scratch_dir(const std::string &name)
  {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / ("granular-io-test-" + name);
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
  }
} // namespace granular::testing

#endif
