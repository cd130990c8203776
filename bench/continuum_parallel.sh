#!/bin/sh
# Parallel efficiency of one Newton step of the continuum μ(I) Stokes solver
# on 2 ranks: runs bench_continuum_throughput --mode parallel on 1 and on 2
# MPI ranks, on the same 2D and 3D meshes, and prints E = t1 / (2 t2) from
# the step times (assembly + linear solve) that the bench prints itself.
#
#   bench/continuum_parallel.sh [build-dir] [extra bench options, e.g. --cells-2d 128 --cells-3d 16]
#
# OpenMPI refuses to run as root and to put 2 ranks on fewer free slots
# unless told: --allow-run-as-root and --oversubscribe are added for it.
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
bench="$build/bin/bench_continuum_throughput"
[ -x "$bench" ] || { echo "continuum_parallel.sh: $bench not found (ninja bench_continuum_throughput)" >&2; exit 2; }

. "$(dirname "$0")/mpi_flags.sh"

out1=$(mktemp) out2=$(mktemp)
trap 'rm -f "$out1" "$out2"' EXIT
# shellcheck disable=SC2086
mpirun $mpi_flags -np 1 "$bench" --mode parallel "$@" | tee "$out1"
# shellcheck disable=SC2086
mpirun $mpi_flags -np 2 "$bench" --mode parallel "$@" | tee "$out2"

field() { # field <file> <dim> <key>
  grep "^PARALLEL dim=$2 " "$1" | tr ' ' '\n' | sed -n "s/^$3=//p"
}
for dim in 2 3; do
  t1=$(field "$out1" $dim step_s) t2=$(field "$out2" $dim step_s)
  a1=$(field "$out1" $dim assembly_s) a2=$(field "$out2" $dim assembly_s)
  s1=$(field "$out1" $dim solve_s) s2=$(field "$out2" $dim solve_s)
  dofs=$(field "$out1" $dim dofs)
  [ -n "$t1" ] && [ -n "$t2" ] || { echo "continuum_parallel.sh: no PARALLEL dim=$dim line" >&2; exit 1; }
  awk -v d="$dim" -v n="$dofs" -v t1="$t1" -v t2="$t2" -v a1="$a1" -v a2="$a2" -v s1="$s1" -v s2="$s2" 'BEGIN {
    printf "EFFICIENCY dim=%s dofs=%s t1=%.3f s t2=%.3f s speed-up=%.2f efficiency=t1/(2 t2)=%.2f", d, n, t1, t2, t1 / t2, t1 / (2 * t2);
    printf " (assembly %.2f, solve %.2f)\n", a1 / (2 * a2), s1 / (2 * s2) }'
done
