#ifndef granular_core_mpi_start_h
#define granular_core_mpi_start_h

/**
 * @file
 * What a process does before MPI_Init. Started without mpirun (a
 * "singleton"), Open MPI 4 forks a helper daemon (orted) to serve it. The
 * daemon is only needed for MPI_Comm_spawn, which granular never calls, and
 * it costs every start: a run that stops at a bad parameter file takes
 * 0.65 s instead of 0.82 s, which a test suite of hundreds of short runs
 * notices. Under mpirun the setting has no effect (the process is not a
 * singleton), and a value the user exported is left as it is.
 */

#include <cstdlib>

namespace granular
{
  /// Call first in main(), before deal.II's MPI_InitFinalize.
  inline void prepare_mpi_start()
  {
    ::setenv("OMPI_MCA_ess_singleton_isolated", "1", /*overwrite=*/0);
  }
} // namespace granular

#endif
