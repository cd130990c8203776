#!/usr/bin/env bash
# DEM throughput: granular's DEM against LIGGGHTS on the reference case
# (8000 Hertz spheres, periodic x, y over a frictional wall; docs/bench/liggghts.md).
#
#   bench/dem_vs_liggghts.sh [REF_DIR] [N_STEPS] [ROUNDS]
#
#   REF_DIR  folder with lig_bench.in, lig_common.in, settled_8000.data; default (or "-"):
#            the repository's deck (bench/liggghts/deck) and a bed settled here by
#            `bench_dem_throughput --make-bed` (a few minutes; BED=FILE reuses a data file).
#            GRANULAR_LIGGGHTS_REFERENCE sets it too.
#   N_STEPS  time steps per run (default 2000: a quick run; the reference README uses 20000)
#   ROUNDS   number of alternated rounds LIGGGHTS, ours, LIGGGHTS, ours, ... (default 3)
#
# Environment:
#   BENCH_DEM       our benchmark executable (default <repo>/build/bin/bench_dem_throughput;
#                   it takes the data file as argv[1], the number of steps as argv[2], and prints
#                   "particle-timesteps/s: 1 thread X, 2 threads Y (speed-up S)" or, newer,
#                   "particle-timesteps/s (wall): 1 thread X, 2 threads Y (speed-up S); per CPU
#                   second: A and B"; with the latter, ratios per CPU second are printed too;
#                   a newer one also prints "two independent runs together: Z ...", two
#                   one-thread runs at once that share nothing, and the script sets our
#                   two-thread speed-up beside Z / 1 thread, the machine's two-core figure;
#                   its "cache-line round trip" line is shown with each round)
#   LIGGGHTS        LIGGGHTS executable (default: liggghts on PATH)
#   LIGGGHTS_NP2=1  also run LIGGGHTS on 2 MPI ranks each round (mpirun -np 2) and compare our
#                   2-thread figure with it; by default LIGGGHTS runs serially (1 rank) only.
#   KEEP=1          keep the temporary run directory (logs) and print its path.
#
# LIGGGHTS' throughput is natoms * N_STEPS / "Loop time" (wall clock of the run command, so
# reading the data file and setup are excluded, as in our benchmark, which excludes its warm-up).
# The CPU time of the LIGGGHTS process (user + sys, from bash's `time`) is printed too: CPU
# much smaller than the loop time means the machine was shared. Ratios are taken round by round
# (each of our runs against the LIGGGHTS run just before it) and the median is printed.
#
# LIGGGHTS is only used here, for comparison; it is not a build or test dependency of granular.
# Without it installed the script says so and prints our figures alone.
set -euo pipefail

REF_DIR=${1:-${GRANULAR_LIGGGHTS_REFERENCE:--}}
N_STEPS=${2:-2000}
ROUNDS=${3:-3}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/.." && pwd)
BENCH_DEM=${BENCH_DEM:-$ROOT/build/bin/bench_dem_throughput}
LIGGGHTS=${LIGGGHTS:-liggghts}
LIGGGHTS_NP2=${LIGGGHTS_NP2:-0}

die() { echo "dem_vs_liggghts: $*" >&2; exit 1; }

[[ $N_STEPS =~ ^[0-9]+$ && $N_STEPS -gt 0 ]] || die "N_STEPS must be a positive integer"
[[ $ROUNDS =~ ^[0-9]+$ && $ROUNDS -gt 0 ]] || die "ROUNDS must be a positive integer"
if [[ $REF_DIR != - ]]; then
  for f in lig_bench.in lig_common.in settled_8000.data; do
    [[ -f $REF_DIR/$f ]] || die "missing $REF_DIR/$f"
  done
fi
have_lig=1
command -v "$LIGGGHTS" > /dev/null 2>&1 || have_lig=0

WORK=$(mktemp -d "${TMPDIR:-/tmp}/dem_vs_liggghts.XXXXXX")
if [[ ${KEEP:-0} == 1 ]]; then
  trap 'echo "run directory kept: $WORK"' EXIT
else
  trap 'rm -rf "$WORK"' EXIT
fi
if [[ $REF_DIR == - ]]; then
  cp "$HERE/liggghts/deck/lig_bench.in" "$HERE/liggghts/deck/lig_common.in" "$WORK/"
  if [[ -n ${BED:-} ]]; then
    cp "$BED" "$WORK/settled_8000.data"
  else
    [[ -x $BENCH_DEM ]] || die "$BENCH_DEM not found: build bench_dem_throughput (it settles the bed), or give REF_DIR or BED"
    echo "settling the reference bed with $BENCH_DEM --make-bed ..."
    "$BENCH_DEM" --make-bed "$WORK/settled_8000.data" || die "--make-bed failed"
  fi
  REF_DIR="bench/liggghts/deck + bed settled by bench_dem_throughput --make-bed${BED:+ ($BED)}"
else
  cp "$REF_DIR/lig_bench.in" "$REF_DIR/lig_common.in" "$REF_DIR/settled_8000.data" "$WORK/"
fi
DATA=$WORK/settled_8000.data
NATOMS=$(awk '$2 == "atoms" { print $1; exit }' "$DATA")
[[ -n $NATOMS ]] || die "cannot read the number of atoms from $DATA"

have_ours=0
if [[ -x $BENCH_DEM ]]; then have_ours=1; fi

# ratio A B: A / B to four decimals
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.4f", a / b }'; }

# median of the numbers given as arguments
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { if (NR % 2) print a[(NR + 1) / 2]; else printf "%.6g\n", (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

# run_liggghts TAG NP: prints "throughput loop_seconds cpu_seconds"
run_liggghts() {
  local tag=$1 np=$2 log=$WORK/lig_$1.log cpu
  local -a cmd=("$LIGGGHTS" -in lig_bench.in -var datafile settled_8000.data -var nsteps "$N_STEPS"
                -var skin 0.001 -log "$log")
  if [[ $np -gt 1 ]]; then
    local -a mpi=(mpirun -np "$np")
    [[ $(id -u) == 0 ]] && mpi+=(--allow-run-as-root)
    cmd=("${mpi[@]}" "${cmd[@]}")
  fi
  # CPU time (user + sys) of the LIGGGHTS process, from bash's `time`
  local TIMEFORMAT='%U %S'
  if ! { time (cd "$WORK" && "${cmd[@]}" > "$WORK/lig_$tag.stdout" 2>&1); } 2> "$WORK/lig_$tag.time"; then
    die "LIGGGHTS failed, see $WORK/lig_$tag.stdout (set KEEP=1 to keep it)"
  fi
  cpu=$(awk '{ printf "%.2f", $1 + $2 }' "$WORK/lig_$tag.time")
  awk -v n="$NATOMS" -v s="$N_STEPS" -v cpu="$cpu" \
    '/^Loop time of/ { printf "%.6e %.4f %s\n", n * s / $4, $4, cpu; found = 1; exit }
     END { if (!found) exit 1 }' "$log" || die "no 'Loop time' in $log"
}

# twins_of TAG: the two independent one-thread runs' sum of round TAG ("-" if not printed)
twins_of() {
  sed -n -E 's/^two independent runs together: ([^ ]+) .*/\1/p' "$WORK/ours_$1.txt" | grep . || echo -
}

# run_ours TAG: prints "one_thread two_threads one_cpu two_cpu" (the last two "-" if not printed).
# Accepts both output formats of bench/dem_throughput.cc:
#   particle-timesteps/s: 1 thread X, 2 threads Y (speed-up S)
#   particle-timesteps/s (wall): 1 thread X, 2 threads Y (speed-up S); per CPU second: A and B
run_ours() {
  local tag=$1 out=$WORK/ours_$1.txt line wall cpu
  "$BENCH_DEM" "$DATA" "$N_STEPS" > "$out" 2>&1 || { cat "$out" >&2; die "$BENCH_DEM failed"; }
  line=$(grep -m1 '^particle-timesteps/s' "$out") || die "cannot parse the output of $BENCH_DEM (see $out)"
  wall=$(sed -n -E 's/^particle-timesteps\/s( \(wall\))?: 1 thread ([^,]+), 2 threads ([^ ;]+).*/\2 \3/p' <<< "$line")
  [[ -n $wall ]] || die "cannot parse '$line' from $BENCH_DEM"
  cpu=$(sed -n -E 's/.*per CPU second: ([^ ]+) and ([^ ;]+).*/\1 \2/p' <<< "$line")
  echo "$wall ${cpu:-- -}"
}

echo "DEM throughput: granular vs LIGGGHTS"
echo "  case     : $REF_DIR ($NATOMS spheres), $N_STEPS steps per run, $ROUNDS round(s)"
echo "  machine  : $(nproc) cores, $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null)"
echo "  load avg : $(cut -d' ' -f1-3 /proc/loadavg) (before)"
if [[ $have_lig == 1 ]]; then
  echo "  LIGGGHTS : $("$LIGGGHTS" -log none < /dev/null 2> /dev/null | grep -m1 -o 'LIGGGHTS-PUBLIC [0-9.]*' || echo "$LIGGGHTS"), serial (1 MPI rank)"
else
  echo "  LIGGGHTS : not found ('$LIGGGHTS'; Debian: apt-get install -y liggghts) -> our figures only"
  [[ $have_ours == 1 ]] || die "neither LIGGGHTS nor $BENCH_DEM: nothing to run"
fi
if [[ $have_ours == 1 ]]; then
  echo "  ours     : $BENCH_DEM"
else
  echo "  ours     : $BENCH_DEM not found (build target bench_dem_throughput) -> LIGGGHTS only"
fi
echo

lig=() lig2=() one=() two=() r1=() r2=() r2mpi=() rc1=() rc2=() sp=() ceil=()

# show_runs TAG: our runs of round TAG as the benchmark printed them (steps, KE, state hash) and,
# from a newer benchmark, the cache-line round trip between two threads before and after the
# two-thread run (~100 ns or ~400 ns on the project's machine: which of its two states the run met)
show_runs() {
  grep -E '^  (ours, |cache-line round trip)' "$WORK/ours_$1.txt" | sed 's/^/           /' || true
}

# note_speedup TAG ONE TWO: our two-thread speed-up of round TAG and, if the benchmark printed
# it, the two independent one-thread runs' sum over our one thread (what two cores give with
# nothing shared, in the same round)
note_speedup() {
  local tw
  sp+=("$(ratio "$3" "$2")")
  tw=$(twins_of "$1")
  if [[ $tw != - ]]; then
    ceil+=("$(ratio "$tw" "$2")")
    printf '           2 threads / 1 thread %.2f; two independent 1-thread runs at once %.2f x 1 thread\n' \
      "${sp[-1]}" "${ceil[-1]}"
  else
    printf '           2 threads / 1 thread %.2f\n' "${sp[-1]}"
  fi
}
for ((k = 1; k <= ROUNDS; k++)); do
  if [[ $have_lig == 0 ]]; then # ours alone
    res=$(run_ours "$k")
    read -r o1 o2 c1 c2 <<< "$res"
    one+=("$o1") two+=("$o2")
    printf '  round %d  ours            : 1 thread %.3e, 2 threads %.3e particle-steps/s (load avg %s)\n' \
      "$k" "$o1" "$o2" "$(cut -d' ' -f1 /proc/loadavg)"
    show_runs "$k"
    note_speedup "$k" "$o1" "$o2"
    continue
  fi
  res=$(run_liggghts "$k" 1)
  read -r tp loop cpu <<< "$res"
  lig+=("$tp")
  printf '  round %d  LIGGGHTS 1 rank : %.3e particle-steps/s (loop %.2f s wall; process CPU %.2f s incl. setup -> %.3e per CPU second; load avg %s)\n' \
    "$k" "$tp" "$loop" "$cpu" "$(awk -v n="$NATOMS" -v s="$N_STEPS" -v c="$cpu" 'BEGIN { print (c > 0 ? n * s / c : 0) }')" \
    "$(cut -d' ' -f1 /proc/loadavg)"
  if [[ $LIGGGHTS_NP2 == 1 ]]; then
    res=$(run_liggghts "${k}_np2" 2)
    read -r tp2 loop2 cpu2 <<< "$res"
    lig2+=("$tp2")
    printf '  round %d  LIGGGHTS 2 ranks: %.3e particle-steps/s (loop %.2f s wall, CPU %.2f s)\n' \
      "$k" "$tp2" "$loop2" "$cpu2"
  fi
  if [[ $have_ours == 1 ]]; then
    res=$(run_ours "$k")
    read -r o1 o2 c1 c2 <<< "$res"
    one+=("$o1") two+=("$o2")
    if [[ $c1 != - && -n ${c2:-} && $c2 != - ]]; then
      ligcpu=$(awk -v n="$NATOMS" -v s="$N_STEPS" -v c="$cpu" 'BEGIN { print (c > 0 ? n * s / c : 0) }')
      rc1+=("$(ratio "$c1" "$ligcpu")")
      rc2+=("$(ratio "$c2" "$ligcpu")")
    fi
    r1+=("$(ratio "$o1" "$tp")")
    r2+=("$(ratio "$o2" "$tp")")
    [[ $LIGGGHTS_NP2 == 1 ]] && r2mpi+=("$(ratio "$o2" "$tp2")")
    printf '  round %d  ours            : 1 thread %.3e, 2 threads %.3e particle-steps/s (ratio to LIGGGHTS %.2f, %.2f; load avg %s)\n' \
      "$k" "$o1" "$o2" "${r1[-1]}" "${r2[-1]}" "$(cut -d' ' -f1 /proc/loadavg)"
    show_runs "$k"
    note_speedup "$k" "$o1" "$o2"
    if [[ ${#rc1[@]} -eq $k ]]; then
      printf '           per CPU second: ours 1 thread %.3e, 2 threads %.3e (ratio to LIGGGHTS per CPU second %.2f, %.2f)\n' \
        "$c1" "$c2" "${rc1[-1]}" "${rc2[-1]}"
    fi
  fi
done

print_speedups() {
  [[ ${#sp[@]} -gt 0 ]] || return 0
  printf 'median 2 threads / 1 thread: %.2f' "$(median "${sp[@]}")"
  [[ ${#ceil[@]} -gt 0 ]] && printf '; two independent 1-thread runs at once: %.2f x 1 thread' "$(median "${ceil[@]}")"
  echo
}

echo
echo "  load avg : $(cut -d' ' -f1-3 /proc/loadavg) (after)"
if [[ $have_lig == 0 ]]; then
  printf 'ours median: 1 thread %.3e, 2 threads %.3e particle-timesteps/s (LIGGGHTS not installed: no ratio)\n' \
    "$(median "${one[@]}")" "$(median "${two[@]}")"
  print_speedups
  exit 0
fi
printf 'LIGGGHTS (1 rank) median: %.3e particle-timesteps/s\n' "$(median "${lig[@]}")"
if [[ $LIGGGHTS_NP2 == 1 ]]; then
  printf 'LIGGGHTS (2 ranks) median: %.3e particle-timesteps/s\n' "$(median "${lig2[@]}")"
fi
if [[ $have_ours == 1 ]]; then
  printf 'ours median: 1 thread %.3e, 2 threads %.3e particle-timesteps/s\n' "$(median "${one[@]}")" "$(median "${two[@]}")"
  printf 'median ratio ours/LIGGGHTS(1 rank): 1 thread %.2f, 2 threads %.2f\n' "$(median "${r1[@]}")" "$(median "${r2[@]}")"
  print_speedups
  if [[ ${#rc1[@]} -gt 0 ]]; then
    printf 'median ratio per CPU second (less load-sensitive estimate; LIGGGHTS CPU incl. set-up): 1 thread %.2f, 2 threads %.2f\n' \
      "$(median "${rc1[@]}")" "$(median "${rc2[@]}")"
  fi
  if [[ $LIGGGHTS_NP2 == 1 ]]; then
    printf 'median ratio ours(2 threads)/LIGGGHTS(2 ranks): %.2f\n' "$(median "${r2mpi[@]}")"
  fi
else
  echo "our benchmark ($BENCH_DEM) is missing: LIGGGHTS figure only, no ratio"
fi
