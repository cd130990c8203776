#!/usr/bin/env python3
"""Stands in for a program whose MPI start-up fails: the first FAILURES runs
print what Open MPI prints when MPI_Init aborts and exit 1, the next one
prints "started" and exits 0. With --plain the failures lack Open MPI's
words (a program's own error, which the harness must not run again).

usage: fail_mpi_start.py COUNTER_FILE FAILURES [--plain]
"""
import os, sys

counter, failures = sys.argv[1], int(sys.argv[2])
runs = int(open(counter).read()) if os.path.exists(counter) else 0
with open(counter, "w") as f:
    f.write(str(runs + 1))
if runs < failures:
    if "--plain" not in sys.argv:
        print("*** An error occurred in MPI_Init_thread\n*** on a NULL communicator", file=sys.stderr)
    sys.exit(1)
print("started")
