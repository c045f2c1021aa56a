#!/usr/bin/env bash
# Re-renders the demo goldens (tests/golden/demo_*.png) with GLSKIN (default build-demo's) on OSMesa,
# with the same arguments as tests/demo/CMakeLists.txt. Look at every changed PNG before committing it.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
glskin="${1:-$root/build-demo/src/app/glskin}"
while read -r name args; do
  [ -z "$name" ] && continue
  # shellcheck disable=SC2086
  "$glskin" demo "$name" $args --backend osmesa --quiet --overwrite --output "$root/tests/golden/demo_${name//-/_}.png"
  echo "tests/golden/demo_${name//-/_}.png"
done < "$root/tests/demo/golden_cases.txt"
