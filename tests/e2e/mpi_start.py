"""Running a command whose MPI start-up may fail for reasons of its own.

A process started without mpirun is an Open MPI "singleton". With
OMPI_MCA_ess_singleton_isolated=1 (no helper daemon) every such process
gets job family 0 and shares one session directory (Open MPI's folder for
job family 0 in the system's temporary directory): one that exits removes
it while another is creating it, and that one's MPI_Init aborts ("A call
to mkdir was unable to create the desired directory ... orte_session_dir
failed"). Starting 6 at a time beside a running test suite, 9 starts
failed that way (600 alone had none: the window is narrow); the fuzzer
used to set it, and it cost a CI run. Nothing here sets it any more: the
default singleton forks its own daemon with a job family of its own,
slower to start but without the collision (0 failures in 1800 starts of
the same kind).

Should a start still fail in MPI_Init, the run says nothing about
granular: the harnesses run it again, up to twice, and say so; a run that
fails that way three times is reported as it is.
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
