#!/usr/bin/env bash
# The main job: set up and build what is missing, then run the default scene.
#   bash scripts/run.sh [PARAMETER_FILE] [granular options...]
# Default: params/rayleigh-taylor.prm (the two-phase continuum Rayleigh-Taylor
# fingering of the thesis' bed). Continuum scenes run on GRANULAR_RANKS MPI
# ranks (default: all cores); DEM, dispersion and calibration files on one.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(bash "$here/scripts/setup.sh")
prm=${1:-$here/params/rayleigh-taylor.prm}
[ $# -gt 0 ] && shift
name=$(basename "$prm" .prm)
out=$here/output/$name
ranks=${GRANULAR_RANKS:-$(nproc)}
case "$name" in dem-* | dispersion-* | calibration-*) ranks=1 ;; esac
if [ "$ranks" -gt 1 ] && command -v mpirun > /dev/null; then
  # OpenMPI refuses root unless told (CI containers, fresh machines).
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  mpirun --oversubscribe -np "$ranks" "$build/bin/granular" "$prm" --output "$out" "$@"
else
  "$build/bin/granular" "$prm" --output "$out" "$@"
fi
echo
echo "Output of $name: $out"
echo "  key figures: $out/summary.json"
ls "$out"/*.png 2>/dev/null | sed 's/^/  plot:        /'
