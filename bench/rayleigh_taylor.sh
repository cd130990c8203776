#!/bin/sh
# Cost of the main job (params/rayleigh-taylor.prm, the rayleigh_taylor
# scene) on 1 and on 2 MPI ranks, alternated: for each run the wall time,
# steps, time per step, FGMRES and Newton iterations per step, largest DoF
# count, and the 2-rank speed-up and efficiency t1 / (2 t2) of the same
# simulated interval. The load average is printed beside every figure: a
# figure counts only from a run where nothing else held a core.
#
#   [PRM=file] [RANKS="1 2"] bench/rayleigh_taylor.sh [build-dir] [end-time-s] [rounds] [extra --set options...]
#
# Defaults: build, 2 s of simulated time, 1 round, params/rayleigh-taylor.prm
# (which runs 2.5 s), ranks 1 and 2. PRM=params/rayleigh-taylor-darcy.prm
# benches the bed with the Darcy gas (its figures add the time in the gas
# solve); RANKS=2 skips the one-rank run (no efficiency line then).
set -eu
build=${1:-build}
end=${2:-2}
rounds=${3:-1}
[ $# -gt 3 ] && shift 3 || shift $#
granular="$build/bin/granular"
here=$(cd "$(dirname "$0")/.." && pwd)
prm=${PRM:-$here/params/rayleigh-taylor.prm}
ranks=${RANKS:-1 2}
[ -x "$granular" ] || { echo "rayleigh_taylor.sh: $granular not found (ninja granular)" >&2; exit 2; }

. "$(dirname "$0")/mpi_flags.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

figures() { # figures <dir>: the line of figures from summary.json
  python3 - "$1" <<'EOF'
import json, sys
k = json.load(open(sys.argv[1] + "/summary.json"))["key_figures"]
steps = max(k["steps"], 1)
gas = " gas_s=%.1f gas_picard_last=%d" % (k["gas_wall_time_s"], k["gas_picard_iterations_last"]) \
    if "gas_wall_time_s" in k else ""
print("wall=%.1f s steps=%d s_per_step=%.3f fgmres_per_step=%.1f newton_per_step=%.2f dofs_max=%d rejected=%d%s"
      % (k["wall_time_s"], k["steps"], k["wall_time_s"] / steps, k["linear_iterations"] / steps,
         k["nonlinear_iterations"] / steps, k["dofs_max"], k["rejected_attempts"], gas))
EOF
}
wall() { python3 -c "import json,sys; print(json.load(open(sys.argv[1] + '/summary.json'))['key_figures']['wall_time_s'])" "$1"; }

echo "rayleigh_taylor bench: $prm, End time $end s, $rounds round(s), $(nproc) cores"
r=1
while [ "$r" -le "$rounds" ]; do
  for np in $ranks; do
    dir="$work/r$r-np$np"
    load=$(cut -d' ' -f1-3 /proc/loadavg)
    # shellcheck disable=SC2086
    mpirun $mpi_flags -np $np "$granular" "$prm" --set "Time stepping/End time=$end" \
      --set "Rayleigh-Taylor/Field output interval=0" "$@" --output "$dir" > "$dir.log" 2>&1 ||
      { echo "rayleigh_taylor.sh: run failed, see the log:" >&2; tail -5 "$dir.log" >&2; exit 1; }
    echo "RUN round=$r ranks=$np $(figures "$dir") load_before=\"$load\" load_after=\"$(cut -d' ' -f1-3 /proc/loadavg)\""
  done
  [ "$ranks" = "1 2" ] && awk -v t1="$(wall "$work/r$r-np1")" -v t2="$(wall "$work/r$r-np2")" -v r="$r" 'BEGIN {
    printf "EFFICIENCY round=%s t1=%.1f s t2=%.1f s speed-up=%.2f efficiency=t1/(2 t2)=%.2f\n", r, t1, t2, t1 / t2, t1 / (2 * t2) }'
  r=$((r + 1))
done
