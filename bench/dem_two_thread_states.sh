#!/usr/bin/env bash
# Our two-thread DEM throughput against the machine's cache-line round trip
# between two threads, sampled again and again (docs/bench/liggghts.md,
# "Ninth round"). On a virtual machine whose host moves its vCPUs the
# round trip switches between levels within minutes; this shows what each
# level does to a two-thread run on one bed.
#
#   bench/dem_two_thread_states.sh DATA_FILE [SECONDS=600] [PARTICLE_STEPS=2e7]
#
#   DATA_FILE       a settled bed (the reference case's settled_8000.data, or one
#                   made by `bench_dem_throughput --make-bed`)
#   SECONDS         how long to keep sampling (one sample takes a few seconds)
#   PARTICLE_STEPS  work per sample (2e7: ~1 s on two threads for 8000 spheres)
#
# Environment: BENCH_DEM, our benchmark executable (default
# <repo>/build/bin/bench_dem_throughput).
#
# Each sample is one `--scaling` point on two threads, which measures the round
# trip just before and just after its run. A sample whose two round trips are
# both below 200 ns or both above 300 ns counts for that level; the others
# (the level changed during the run) are printed but left out of the medians.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BENCH_DEM=${BENCH_DEM:-$ROOT/build/bin/bench_dem_throughput}
die() { echo "dem_two_thread_states: $*" >&2; exit 2; }
[[ $# -ge 1 ]] || die "usage: $0 DATA_FILE [SECONDS=600] [PARTICLE_STEPS=2e7]"
DATA=$1 SECONDS_TOTAL=${2:-600} WORK_PER_SAMPLE=${3:-2e7}
[[ -f $DATA ]] || die "cannot read the data file $DATA"
[[ -x $BENCH_DEM ]] || die "$BENCH_DEM not found: build the target bench_dem_throughput"
[[ $SECONDS_TOTAL =~ ^[0-9]+$ ]] || die "SECONDS must be a whole number of seconds, got '$SECONDS_TOTAL'"

n=$(awk '$2 == "atoms" { print $1; exit }' "$DATA")
echo "two-thread DEM throughput against the cache-line round trip: $n particles from $DATA,"
echo "  $WORK_PER_SAMPLE particle-steps per sample, for $SECONDS_TOTAL s; load avg $(cut -d' ' -f1-3 /proc/loadavg) (before)"
echo "  UTC       round trip before, after [ns]   particle-steps/s   load avg"
samples=$(mktemp)
trap 'rm -f "$samples"' EXIT
end=$(($(date +%s) + SECONDS_TOTAL))
while (($(date +%s) < end)); do
  line=$("$BENCH_DEM" --scaling "$DATA" "$WORK_PER_SAMPLE" --only "$n" --threads 2 --kind spheres |
    grep -m1 'line round trip') || die "$BENCH_DEM printed no two-thread point"
  read -r rate before after < <(sed -E 's/.*\(([0-9.e+]+) particle-steps\/s.*line round trip ([0-9]+) ns before, ([0-9]+) after.*/\1 \2 \3/' <<< "$line")
  printf '  %s  %6s, %6s                     %.3e          %s\n' "$(date -u +%H:%M:%S)" "$before" "$after" "$rate" \
    "$(cut -d' ' -f1 /proc/loadavg)"
  echo "$before $after $rate" >> "$samples"
done
echo "  load avg $(cut -d' ' -f1-3 /proc/loadavg) (after)"
awk '
  function sort(a, k,   i, j, t) { # insertion sort of a[1..k]
    for (i = 2; i <= k; i++) for (j = i; j > 1 && a[j - 1] > a[j]; j--) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
  }
  function median(a, k) { return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2 }
  function report(name, a, k) {
    if (k == 0) { printf "%s: no sample\n", name; return }
    sort(a, k)
    printf "%s: %d samples, %.3e particle-steps/s median (%.3e to %.3e)\n", name, k, median(a, k), a[1], a[k]
  }
  $1 < 200 && $2 < 200 { fast[++n_fast] = $3; next }
  $1 > 300 && $2 > 300 { slow[++n_slow] = $3; next }
  { n_mixed++ }
  END {
    report("round trip < 200 ns", fast, n_fast)
    report("round trip > 300 ns", slow, n_slow)
    printf "level changed during the run: %d sample(s)\n", n_mixed
    if (n_fast && n_slow) printf "ratio of the medians: %.3f\n", median(slow, n_slow) / median(fast, n_fast)
  }' "$samples"
