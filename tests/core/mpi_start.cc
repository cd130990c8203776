// core: a process started without mpirun asks Open MPI not to fork its
// helper daemon, unless the user exported a choice of their own.
#include <granular/core/mpi_start.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

TEST_CASE("prepare_mpi_start: a singleton runs without the orted daemon", "[core][mpi]")
{
  const char *name = "OMPI_MCA_ess_singleton_isolated";
  ::unsetenv(name);
  granular::prepare_mpi_start();
  REQUIRE(std::getenv(name) != nullptr);
  CHECK(std::string(std::getenv(name)) == "1");

  ::setenv(name, "0", 1); // the user's own choice stays
  granular::prepare_mpi_start();
  CHECK(std::string(std::getenv(name)) == "0");
  ::unsetenv(name);
}
