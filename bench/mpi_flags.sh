# Sourced by the bench scripts: sets mpi_flags for mpirun. OpenMPI refuses
# to run as root and to put 2 ranks on fewer free slots unless told.
mpi_flags=""
if mpirun --version 2>&1 | grep -qi "open mpi"; then
  mpi_flags="--oversubscribe"
  [ "$(id -u)" = 0 ] && mpi_flags="$mpi_flags --allow-run-as-root"
fi
