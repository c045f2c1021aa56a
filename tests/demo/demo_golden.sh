#!/usr/bin/env bash
# Golden-image test of one demo picture: renders it with `glskin demo` and compares it with
# tests/golden/demo_NAME.png (the demo's name with '-' as '_'). On a failure the actual image and a
# diff image stay in OUT_DIR, and the metrics are printed.
# Usage: demo_golden.sh GLSKIN GOLDEN_DIR OUT_DIR NAME TAG COMPARE_OPTIONS -- DEMO_ARGS...
# (TAG, e.g. the backend, tells apart several renders compared with the same golden.)
set -euo pipefail
glskin="$1" golden_dir="$2" out_dir="$3" name="$4" tag="$5"
shift 5
compare_options=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do compare_options+=("$1"); shift; done
shift
golden="$golden_dir/demo_${name//-/_}.png"
mkdir -p "$out_dir"
actual="$out_dir/demo_${name}_$tag.actual.png"
diff="$out_dir/demo_${name}_$tag.diff.png"
"$glskin" demo "$name" "$@" --quiet --overwrite --output "$actual"
if [ ! -f "$golden" ]; then
  echo "FAIL: no golden image $golden (make it with tests/demo/update_goldens.sh, look at it, commit it)"
  exit 1
fi
if "$glskin" compare "$golden" "$actual" --overwrite --diff "$diff" "${compare_options[@]}"; then
  rm -f "$actual" "$diff"
else
  echo "FAIL: demo $name differs from its golden; actual: $actual, diff: $diff"
  exit 1
fi
