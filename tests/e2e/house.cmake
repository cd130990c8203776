# Two ranks and a signal (issue 27, reliability 2). Reproduced on the
# landed build with tests/e2e/rayleigh_taylor/single-mode.prm on two ranks:
# SIGTERM or SIGINT to mpirun, or to its process group (Ctrl-C), exited 1
# with no summary.json. Open MPI's mpirun passes the signal on to the ranks
# as SIGTERM only odls_base_sigkill_timeout (1 s) later and kills them 1 s
# after that, before they had written anything, and it exits 1 whatever
# the ranks return (README.md, exit codes). SIGTERM to one rank alone hung:
# that rank stopped at its progress update while the other went on into
# the next step's collectives. Now the ranks agree at every progress update
# (an MPI_Allreduce of the flag), all stop at the same step, and rank 0
# writes an "interrupted" summary.json at once, before the scene's last
# output, and again after it: one second is enough for the summary. Given
# time (--mca odls_base_sigkill_timeout 30) the last output is written too.
if(MPIEXEC_PROGRAM)
  set(house_mpi ${MPIEXEC_PROGRAM} --allow-run-as-root --oversubscribe)
  set(house_rt ${granular} ${e2e}/rayleigh_taylor/single-mode.prm --set "Time stepping/End time=60")
  # signal; to whom interrupt.py sends it (probe/interrupt.py --to); what
  # mpirun returns; mpirun's grace before it kills the ranks [s] (Open MPI's
  # default 1); whether the scene had the time to write all (the last
  # series and the final message).
  foreach(way "TERM;rank;143;1;all" "TERM;ranks;143;1;all" "TERM;process;1;1;summary" "INT;process;1;1;summary"
              "TERM;group;1;1;summary" "INT;group;1;1;summary" "TERM;process;1;30;all")
    list(GET way 0 sig)
    list(GET way 1 to)
    list(GET way 2 rc)
    list(GET way 3 grace)
    list(GET way 4 written)
    string(TOLOWER "house_mpi_sig${sig}_to_${to}_grace_${grace}" name)
    set(all_written)
    if(written STREQUAL "all")
      set(all_written --once "stopped by SIGTERM" --file ${work}/${name} statistics.csv)
    endif()
    granular_e2e(${name}
      --exit ${rc} --status ${work}/${name} interrupted ${all_written}
      -- ${GRANULAR_PYTHON} ${e2e}/probe/interrupt.py --signal ${sig} --to ${to} --after 3 --within 90
         --dir ${work}/${name}
         -- ${house_mpi} --mca odls_base_sigkill_timeout ${grace} -np 2 ${house_rt} --output ${work}/${name})
    # With a 1 s grace the ranks must reach their next progress update
    # (one step of the single mode: a fraction of a second) within that
    # second; other tests on the same cores (seen at load 6) can stretch a
    # step past it. Alone, the check is of the code, not of the load.
    set_tests_properties(e2e:${name} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
  endforeach()
endif()
