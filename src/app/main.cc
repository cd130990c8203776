// The `granular` executable: MPI set-up, then the shared driver
// (src/app/driver.cc). Serial scenes run on rank 0 and print once.
#include "driver.h"

#include <deal.II/base/mpi.h>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return granular::run_granular(argc, argv);
}
