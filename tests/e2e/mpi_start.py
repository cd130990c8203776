"""Running a command whose MPI start-up may fail for reasons of its own.

Open MPI's MPI_Init now and then aborts on a loaded machine before the
program has run a line of its own ("ompi_rte_init failed", once in a few
thousand starts of a test suite that launches hundreds of them). Such a run
says nothing about granular, so the harnesses run it again, up to twice, and
say so; a run that fails the same way three times is reported as it is.
"""
import sys

# What Open MPI prints when MPI_Init itself fails; granular never prints these.
SIGNS = ("An error occurred in MPI_Init", "It looks like MPI_INIT failed", "It looks like orte_init failed")


def mpi_start_failed(proc):
    err = proc.stderr or ""
    if isinstance(err, bytes):
        err = err.decode("utf-8", "replace")
    return proc.returncode != 0 and any(s in err for s in SIGNS)


def run_retrying_mpi_start(run, attempts=3):
    """run() starts the command and returns its CompletedProcess."""
    for attempt in range(1, attempts + 1):
        proc = run()
        if attempt == attempts or not mpi_start_failed(proc):
            return proc
        print(f"note: Open MPI failed to start (attempt {attempt} of {attempts}): running the command again",
              file=sys.stderr)
