// The `granular` executable: MPI set-up, then the shared driver
// (src/app/driver.cc). Serial scenes run on rank 0 and print once.
#include "driver.h"

#include <granular/core/mpi_start.h>

#include <deal.II/base/mpi.h>

int main(int argc, char **argv)
{
  granular::prepare_mpi_start();
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return granular::run_granular(argc, argv);
}
