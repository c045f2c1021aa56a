#!/usr/bin/env bash
# End-to-end tests of `glskin view` in a real GLFW window. The caller starts the X server (the ctest
# command runs this script under xvfb-run), except for the no_display case, which must have none.
#
# Usage: viewer_test.sh CASE GLSKIN OUT_DIR [ARGS...]
#   match MODEL SIZE TIME [RENDER/VIEW ARGS...]  view --no-ui screenshot == render, same everything
#   keys MODEL SIZE TIME KEYS RENDER_TIME [RENDER ARGS...]  view at TIME, keys pressed (--keys), == render
#   scripted NAME MODEL SIZE TIME VIEW_ARGS -- RENDER_ARGS  view with VIEW_ARGS == render with RENDER_ARGS
#                                                (blend weights vs render --blend, IK vs render --ik-*)
#   wireframe MODEL SIZE TIME                     W changes the picture (and only the mesh's pixels)
#   screenshot_key MODEL                          P writes glskin_view_0001.png, then _0002 (never overwrites)
#   resize MODEL SIZE NEW_SIZE TIME               resized after the first frame: == render at NEW_SIZE
#   bad_model GOOD BAD                            a bad file (first or dropped later) keeps the viewer alive
#   no_display MODEL                              exit 2, one line that suggests 'glskin render'
#   demo NAME SIZE TIME|-                         view --demo --no-ui screenshot == glskin demo
#   panel MODEL SIZE TIME PNG                     a screenshot with the panel (looked at by a person)
set -u
case_name="$1" glskin="$2" out="$3"
shift 3
mkdir -p "$out"
# Strict by default: on llvmpipe the window (GLX) and headless (EGL/OSMesa) images are byte-identical.
# On another driver set GLSKIN_VIEWER_COMPARE, e.g. "--threshold 8 --max-diff 255 --max-fraction 0.002".
compare_args=${GLSKIN_VIEWER_COMPARE:---max-diff 0}
fail() { echo "FAIL: $*"; exit 1; }

compare_pair() {  # RENDER.png VIEW.png DIFF.png
  # shellcheck disable=SC2086
  "$glskin" compare "$1" "$2" --diff "$3" --overwrite $compare_args || fail "view and render differ ($3)"
}

case "$case_name" in
  match)
    model="$1" size="$2" time="$3"
    shift 3
    name="match_$(basename "$model" .gltf)_${size}_${time}"
    "$glskin" render "$model" --size "$size" --time "$time" --output "$out/${name}_render.png" --overwrite --quiet "$@" ||
      fail "render failed"
    rm -f "$out/${name}_view.png"
    "$glskin" view "$model" --size "$size" --time "$time" --no-ui --exit-after-frames 3 \
      --screenshot "$out/${name}_view.png" --quiet "$@" || fail "view exited $?"
    compare_pair "$out/${name}_render.png" "$out/${name}_view.png" "$out/${name}_diff.png"
    ;;
  keys)
    model="$1" size="$2" time="$3" keys="$4" render_time="$5"
    shift 5
    name="keys_$(tr -c 'a-zA-Z0-9' '_' <<<"$keys")_${render_time}"
    "$glskin" render "$model" --size "$size" --time "$render_time" --output "$out/${name}_render.png" --overwrite \
      --quiet "$@" || fail "render failed"
    rm -f "$out/${name}_view.png"
    "$glskin" view "$model" --size "$size" --time "$time" --keys "$keys" --no-ui --exit-after-frames 3 \
      --screenshot "$out/${name}_view.png" --quiet || fail "view exited $?"
    compare_pair "$out/${name}_render.png" "$out/${name}_view.png" "$out/${name}_diff.png"
    ;;
  scripted)
    name="$1" model="$2" size="$3" time="$4"
    shift 4
    view_args=()
    while [ $# -gt 0 ] && [ "$1" != "--" ]; do view_args+=("$1"); shift; done
    [ $# -gt 0 ] && shift
    "$glskin" render "$model" --size "$size" --time "$time" --output "$out/${name}_render.png" --overwrite --quiet "$@" ||
      fail "render failed"
    rm -f "$out/${name}_view.png"
    "$glskin" view "$model" --size "$size" --time "$time" --no-ui --exit-after-frames 3 \
      --screenshot "$out/${name}_view.png" --quiet "${view_args[@]}" || fail "view exited $?"
    compare_pair "$out/${name}_render.png" "$out/${name}_view.png" "$out/${name}_diff.png"
    ;;
  wireframe)
    model="$1" size="$2" time="$3"
    "$glskin" render "$model" --size "$size" --time "$time" --output "$out/wire_render.png" --overwrite --quiet ||
      fail "render failed"
    rm -f "$out/wire_view.png"
    "$glskin" view "$model" --size "$size" --time "$time" --keys W --no-ui --exit-after-frames 3 \
      --screenshot "$out/wire_view.png" --quiet || fail "view exited $?"
    # The corners are background in both; a wireframe differs from the filled mesh somewhere.
    "$glskin" compare "$out/wire_render.png" "$out/wire_view.png" >/dev/null && fail "wireframe looks like the filled mesh"
    ;;
  screenshot_key)
    model="$1"
    dir="$out/screenshot_key"
    rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || fail "no folder $dir"
    for run in 1 2; do
      "$glskin" view "$model" --size 160x120 --keys VP --exit-after-frames 3 --quiet || fail "view exited $? (run $run)"
    done
    [ -s glskin_view_0001.png ] && [ -s glskin_view_0002.png ] || fail "expected glskin_view_0001.png and _0002.png: $(ls)"
    [ ! -e glskin_view_0003.png ] || fail "one screenshot per P: $(ls)"
    ;;
  empty)
    # No model at all: the window opens and shows the background until a file is dropped or typed.
    "$glskin" view --size 200x100 --exit-after-frames 3 --screenshot "$out/empty.png" --quiet || fail "view exited $?"
    [ -s "$out/empty.png" ] || fail "no screenshot"
    ;;
  resize)
    model="$1" size="$2" new_size="$3" time="$4"
    name="resize_${size}_to_${new_size}"
    "$glskin" render "$model" --size "$new_size" --time "$time" --output "$out/${name}_render.png" --overwrite --quiet ||
      fail "render failed"
    rm -f "$out/${name}_view.png"
    "$glskin" view "$model" --size "$size" --then-size "$new_size" --time "$time" --no-ui --exit-after-frames 8 \
      --screenshot "$out/${name}_view.png" --quiet || fail "view exited $?"
    compare_pair "$out/${name}_render.png" "$out/${name}_view.png" "$out/${name}_diff.png"
    ;;
  bad_model)
    good="$1" bad="$2"
    # A bad file on the command line: the window still opens and runs, the error is reported, exit 0.
    err=$("$glskin" view "$bad" --exit-after-frames 3 --screenshot "$out/bad_first.png" 2>&1 >/dev/null)
    code=$?
    [ "$code" -eq 0 ] || fail "bad model first: exit $code: $err"
    grep -qF "$(basename "$bad")" <<<"$err" || fail "bad model first: error not reported: $err"
    [ -s "$out/bad_first.png" ] || fail "bad model first: no screenshot"
    # A good model, then the bad one dropped on it: the good one stays on show, unchanged.
    "$glskin" render "$good" --size 256x256 --time 0.5 --output "$out/bad_later_render.png" --overwrite --quiet ||
      fail "render failed"
    err=$("$glskin" view "$good" --then-open "$bad" --size 256x256 --time 0.5 --no-ui --exit-after-frames 4 \
      --screenshot "$out/bad_later_view.png" 2>&1 >/dev/null)
    code=$?
    [ "$code" -eq 0 ] || fail "bad model later: exit $code: $err"
    grep -qF "$(basename "$bad")" <<<"$err" || fail "bad model later: error not reported: $err"
    compare_pair "$out/bad_later_render.png" "$out/bad_later_view.png" "$out/bad_later_diff.png"
    echo "ok: $err"
    ;;
  no_display)
    model="$1"
    err=$(env -u DISPLAY -u WAYLAND_DISPLAY "$glskin" view "$model" --exit-after-frames 1 2>&1 >/dev/null)
    code=$?
    [ "$code" -eq 2 ] || fail "no display: exit $code, expected 2: $err"
    [ "$(grep -c '' <<<"$err")" -eq 1 ] || fail "no display: expected one line: $err"
    grep -qF "glskin render" <<<"$err" || fail "no display: message does not suggest glskin render: $err"
    echo "ok: $err"
    ;;
  demo)
    demo="$1" size="$2" time="$3"
    name="demo_${demo}_${size}_${time}"
    time_args=(--time "$time")
    [ "$time" = "-" ] && time_args=()  # a still demo takes no --time
    "$glskin" demo "$demo" --size "$size" "${time_args[@]}" --output "$out/${name}_demo.png" --overwrite --quiet ||
      fail "demo failed"
    rm -f "$out/${name}_view.png"
    "$glskin" view --demo "$demo" --size "$size" "${time_args[@]}" --no-ui --exit-after-frames 3 \
      --screenshot "$out/${name}_view.png" --quiet || fail "view exited $?"
    compare_pair "$out/${name}_demo.png" "$out/${name}_view.png" "$out/${name}_diff.png"
    ;;
  panel)
    model="$1" size="$2" time="$3" png="$4"
    rm -f "$png"
    "$glskin" view "$model" --size "$size" --time "$time" --exit-after-frames 5 --screenshot "$png" --quiet ||
      fail "view exited $?"
    [ -s "$png" ] || fail "no screenshot"
    ;;
  *)
    fail "unknown case $case_name"
    ;;
esac
echo "ok: $case_name"
