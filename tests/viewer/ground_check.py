#!/usr/bin/env python3
"""The viewer's ground (G) and shadow (S), checked at positions computed here, in real GLFW windows.

Three `glskin view --no-ui` screenshots of the same frame: ground off, grid only, grid + shadow, with the
key light coming from +X (--light 1,1,0.3). The camera is the auto camera, which `render --annotations`
writes (K, R, t); the viewer frames exactly as render does (the viewer's match tests). The plane's height
(the lowest point of the clip) and the grid step (the 1-2-5 step at or below a quarter of the bounding
radius) come from `glskin pose` over the same 64 samples of the clip.
- grid: pixels on grid lines (world x = k * step on the plane) brighten with the grid on; pixels in the
  middle of grid cells do not change.
- shadow: the shadow of a joint (inside the mesh) cast along the light onto the plane is darker with the
  shadow on than off (a shadow there would be 60 % dark); the same point mirrored to the lit side is not.
The PNGs are decoded with the tests' own reader (zlib alone).
Usage: ground_check.py GLSKIN MODEL OUT_DIR"""
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "app"))
from png_box import read_png  # noqa: E402

glskin, model, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
SIZE, TIME, ANIMATION = (480, 400), 0.7, "wave"
LIGHT = (1.0, 1.0, 0.3)  # towards the light
common = ["--size", "%dx%d" % SIZE, "--time", str(TIME), "--animation", ANIMATION, "--light", ",".join(map(str, LIGHT))]


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("FAIL: %s exited %d: %s" % (" ".join(cmd), r.returncode, r.stderr.strip()))
    return r.stdout


def shot(name, ground, shadow):
    png = os.path.join(out, "ground_%s.png" % name)
    run([glskin, "view", model, "--no-ui", "--exit-after-frames", "3", "--quiet", "--screenshot", png,
         "--ground", ground, "--shadow", shadow] + common)
    width, height, channels, rows = read_png(png)
    assert (width, height) == SIZE, (width, height)
    return lambda x, y: tuple(rows[y][x * channels:x * channels + 3])


# The camera (OpenCV convention: pixel ~ K (R X + t)).
annotations = os.path.join(out, "ground_annotations.json")
run([glskin, "render", model, "--output", os.path.join(out, "ground_render.png"), "--overwrite", "--quiet",
     "--annotations", annotations] + common)
frame = json.load(open(annotations))["frames"][0]
K, R, t = frame["camera"]["K"], frame["camera"]["R"], frame["camera"]["t"]


def pixel(p):
    c = [sum(R[3 * i + j] * p[j] for j in range(3)) + t[i] for i in range(3)]
    u = K[0] * c[0] / c[2] + K[2]
    v = K[4] * c[1] / c[2] + K[5]
    return int(math.floor(u)), int(math.floor(v))


# The plane and the grid step, from the CPU pose over the clip (as skin::animated_bounds samples it).
duration = json.loads(run([glskin, "pose", model, "--animation", ANIMATION, "--quiet"]))["animation"]["duration"]
times = ",".join("%.9g" % (duration * i / 63) for i in range(64))
pose = json.loads(run([glskin, "pose", model, "--animation", ANIMATION, "--times", times, "--quiet"]))
lo, hi = [math.inf] * 3, [-math.inf] * 3
for f in pose["frames"]:
    for m in f["meshes"]:
        p = m["positions"]
        for axis in range(3):
            lo[axis] = min(lo[axis], min(p[axis::3]))
            hi[axis] = max(hi[axis], max(p[axis::3]))
radius = 0.5 * math.dist(lo, hi)
decade = 10 ** math.floor(math.log10(radius / 4))
step = next(s * decade for s in (5, 2, 1) if s * decade <= radius / 4 * 1.0001)
height = lo[1]
print("plane y = %.4f, radius %.4f, grid step %g" % (height, radius, step))

off, grid, both = shot("off", "off", "off"), shot("grid", "on", "off"), shot("shadow", "on", "on")
x0, x1, y0, y1 = frame["bbox"]
failures = []


def inside_model(px, py):
    return x0 - 3 <= px <= x1 + 3 and y0 - 3 <= py <= y1 + 3


def brightness(c):
    return sum(c)


# Grid: points on lines x = k * step in front of the model, and cell centres beside them.
on_line = cell = 0
for k in range(-3, 4):
    for z in (1.0, 1.5, 2.0):
        zc = (math.floor(z / step) + 0.5) * step  # a cell centre row
        for p, is_line in (((k * step, height, zc), True), (((k + 0.5) * step, height, zc), False)):
            px, py = pixel(p)
            if not (2 <= px < SIZE[0] - 2 and 2 <= py < SIZE[1] - 2) or inside_model(px, py):
                continue
            if is_line:
                # The line is a pixel or two wide: the brightest change in the 3x3 around it.
                gain = max(brightness(grid(px + dx, py + dy)) - brightness(off(px + dx, py + dy))
                           for dx in (-1, 0, 1) for dy in (-1, 0, 1))
                on_line += 1
                if gain < 30:
                    failures.append("grid line at %s (pixel %d,%d): brighter by only %d" % (p, px, py, gain))
            else:
                cell += 1
                if grid(px, py) != off(px, py):
                    failures.append("cell centre %s (pixel %d,%d) changed: %s vs %s" % (p, px, py, grid(px, py),
                                                                                      off(px, py)))
print("grid: %d line points, %d cell centres checked" % (on_line, cell))
if on_line < 6 or cell < 6:
    failures.append("too few grid points in view (%d lines, %d cells)" % (on_line, cell))

# Shadow: each joint's shadow on the plane along the light, and its mirror image on the lit side.
length = math.sqrt(sum(c * c for c in LIGHT))
L = [c / length for c in LIGHT]
shadowed = 0
for joint in frame["joints"][1:]:
    j = joint["world"]
    drop = (j[1] - height) / L[1]
    if drop < 0.5:
        continue  # too close to the plane: its shadow is under the model
    s = (j[0] - L[0] * drop, height, j[2] - L[2] * drop)
    lit = (j[0] + L[0] * drop, height, j[2] - L[2] * drop)
    for p, expect_dark in ((s, True), (lit, False)):
        px, py = pixel(p)
        if not (1 <= px < SIZE[0] - 1 and 1 <= py < SIZE[1] - 1) or inside_model(px, py):
            continue
        a = sum(brightness(both(px + dx, py + dy)) for dx in (-1, 0, 1) for dy in (-1, 0, 1))
        b = sum(brightness(grid(px + dx, py + dy)) for dx in (-1, 0, 1) for dy in (-1, 0, 1))
        if expect_dark:
            shadowed += 1
            if not a < 0.6 * b:
                failures.append("shadow at %s (pixel %d,%d): %d vs %d without the shadow" % (p, px, py, a, b))
        elif a != b:
            failures.append("lit side %s (pixel %d,%d) changed by the shadow: %d vs %d" % (p, px, py, a, b))
print("shadow: %d joint shadows checked" % shadowed)
if shadowed < 2:
    failures.append("fewer than 2 joint shadows in view")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
