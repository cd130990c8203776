#!/usr/bin/env bash
# Regenerates docs/parameters/<scene>.md from the declarations in the code
# (`granular --print-parameters SCENE --format markdown`): never edit those
# files by hand. The e2e test `e2e:parameter_docs_current` fails when stale.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
granular=${1:-$here/build/bin/granular}
mkdir -p "$here/docs/parameters"
index="$here/docs/parameters/README.md"
{
  echo "# Parameter reference"
  echo
  echo "Generated from the code by scripts/generate-parameter-docs.sh; one page per scene."
  echo
} > "$index"
"$granular" --list-scenes | while IFS=$'\t' read -r scene description; do
  "$granular" --print-parameters "$scene" --format markdown < /dev/null > "$here/docs/parameters/$scene.md"
  echo "- [$scene]($scene.md): $description" >> "$index"
done
