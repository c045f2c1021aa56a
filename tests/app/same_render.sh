#!/usr/bin/env bash
# Renders one frame twice with different options and requires identical images.
# Usage: same_render.sh GLSKIN OUT_DIR NAME "COMMON ARGS" "ARGS A" "ARGS B"
set -euo pipefail
glskin="$1" out="$2" name="$3"
mkdir -p "$out"
# shellcheck disable=SC2086  # the argument strings are word lists on purpose
"$glskin" render $4 $5 --quiet --overwrite --no-contact-sheet --output "$out/$name.a.png"
# shellcheck disable=SC2086
"$glskin" render $4 $6 --quiet --overwrite --no-contact-sheet --output "$out/$name.b.png"
"$glskin" compare "$out/$name.a.png" "$out/$name.b.png" --max-diff 0
