#!/usr/bin/env python3
"""Click-to-pick and the panel's Material section, in a real GLFW window: `glskin view --pick X,Y` clicks
view pixel X,Y after the first frame and prints the section's lines. The pixel is the projection of the
quad's centre (node 0 at the origin) through the camera `render --annotations` reports for the same frame;
the expected text is built here from the file's JSON and, for the animated material factors
(KHR_animation_pointer), from `glskin pose`'s per-frame "pointers" at the same time: the panel shows the
frame's values, not the file's. A click on the background picks nothing.
Usage: pick_check.py GLSKIN MODEL OUT_DIR   (MODEL: tests/app/data/pointer_scene.gltf)"""
import json
import math
import os
import subprocess
import sys

glskin, model, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
SIZE, TIME = "256x256", 0.5


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("FAIL: %s exited %d: %s" % (" ".join(cmd), r.returncode, r.stderr.strip()))
    return r.stdout


annotations = os.path.join(out, "pick_annotations.json")
run([glskin, "render", model, "--size", SIZE, "--time", str(TIME), "--output", os.path.join(out, "pick_render.png"),
     "--overwrite", "--quiet", "--annotations", annotations])
camera = json.load(open(annotations))["frames"][0]["camera"]
K, t = camera["K"], camera["t"]
# The origin: pixel = K t / t_z.
u, v = K[0] * t[0] / t[2] + K[2], K[4] * t[1] / t[2] + K[5]


def pick(x, y):
    lines = run([glskin, "view", model, "--size", SIZE, "--time", str(TIME), "--no-ui", "--exit-after-frames", "2",
                 "--quiet", "--pick", "%d,%d" % (x, y)]).splitlines()
    return [line[len("picked: "):] for line in lines if line.startswith("picked: ")]


gltf = json.load(open(model))
pointers = json.loads(run([glskin, "pose", model, "--times", str(TIME), "--quiet"]))["frames"][0]["pointers"]
m = "/materials/0/"
g = lambda v: "%.3g" % v  # noqa: E731  (the panel's number format, C's %.3g)
base = pointers[m + "pbrMetallicRoughness/baseColorFactor"]
material = gltf["materials"][0]
assert material["alphaMode"] == "MASK" and not material.get("doubleSided", False)
tt = m + "pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform/"
offset, rotation, scale = pointers[tt + "offset"], pointers[tt + "rotation"], pointers[tt + "scale"]
texture = material["pbrMetallicRoughness"]["baseColorTexture"]["index"]
image = gltf["textures"][texture]["source"]
want = [
    "node 0 '%s', mesh 0, primitive 0" % gltf["nodes"][0]["name"],
    "material 0 '%s'" % material["name"],
    "baseColorFactor " + " ".join(g(c) for c in base),
    "metallicFactor %s  roughnessFactor %s" % (g(pointers[m + "pbrMetallicRoughness/metallicFactor"]),
                                               g(pointers[m + "pbrMetallicRoughness/roughnessFactor"])),
    "emissiveFactor " + " ".join(g(c) for c in pointers[m + "emissiveFactor"]),
    "baseColorTexture: texture %d (image %d, embedded), TEXCOORD_0, transform offset (%s, %s) rotation %s "
    "scale (%s, %s)" % (texture, image, g(offset[0]), g(offset[1]), g(rotation), g(scale[0]), g(scale[1])),
    "metallicRoughnessTexture: none",
    "normalTexture: texture %d (image %d, embedded), TEXCOORD_0, scale %s"
    % (material["normalTexture"]["index"], image, g(pointers[m + "normalTexture/scale"])),
    "occlusionTexture: texture %d (image %d, embedded), TEXCOORD_%d, strength %s"
    % (material["occlusionTexture"]["index"], image, material["occlusionTexture"]["texCoord"],
       g(pointers[m + "occlusionTexture/strength"])),
    "emissiveTexture: none",
    "alphaMode MASK, alphaCutoff %s, single-sided" % g(pointers[m + "alphaCutoff"]),
    "extensions: KHR_materials_emissive_strength %s, KHR_texture_transform"
    % g(pointers[m + "extensions/KHR_materials_emissive_strength/emissiveStrength"]),
]
# The values are the animated ones, not the file's (else this test would not see item 4 at all).
assert base != material["pbrMetallicRoughness"]["baseColorFactor"], "pick a time where the colour is animated"
got = pick(int(math.floor(u)), int(math.floor(v)))
print("clicked %d,%d:" % (u, v))
print("\n".join("  " + line for line in got))
failures = ["line %d: got %r, want %r" % (i, a, b) for i, (a, b) in enumerate(zip(got, want)) if a != b]
if len(got) != len(want):
    failures.append("%d lines, want %d" % (len(got), len(want)))
nothing = pick(2, 2)
if nothing != ["nothing at 2,2"]:
    failures.append("the background corner picked %r" % nothing)
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
