#!/usr/bin/env bash
# Golden-image test: renders one frame with `glskin render` and compares it with tests/golden/NAME.png.
# On a failure the actual image and a diff image stay in OUT_DIR, and the metrics are printed.
# Usage: golden.sh GLSKIN GOLDEN_DIR OUT_DIR NAME TAG COMPARE_OPTIONS -- RENDER_ARGS...
# (TAG, e.g. the backend, tells apart several renders compared with the same NAME.png.)
set -euo pipefail
glskin="$1" golden_dir="$2" out_dir="$3" name="$4" tag="$5"
shift 5
compare_options=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do compare_options+=("$1"); shift; done
shift
mkdir -p "$out_dir"
actual="$out_dir/${name}_$tag.actual.png"
diff="$out_dir/${name}_$tag.diff.png"
"$glskin" render "$@" --quiet --overwrite --no-contact-sheet --output "$actual"
if [ ! -f "$golden_dir/$name.png" ]; then
  echo "FAIL: no golden image $golden_dir/$name.png (make it with scripts/update-goldens, look at it, commit it)"
  exit 1
fi
if "$glskin" compare "$golden_dir/$name.png" "$actual" --overwrite --diff "$diff" "${compare_options[@]}"; then
  rm -f "$actual" "$diff"
else
  echo "FAIL: $name differs from its golden; actual: $actual, diff: $diff"
  exit 1
fi
