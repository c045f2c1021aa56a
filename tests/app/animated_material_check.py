#!/usr/bin/env python3
"""render applies KHR_animation_pointer material values. Writes a unit quad facing the camera whose
KHR_materials_unlit material's baseColorFactor is animated LINEAR from (1, 0, 0, 1) at t = 0 to
(0, 0, 1, 1) at t = 1, and a second clip animating a KHR_lights_punctual directional light's intensity
from 0 to 2 on a lit white quad. Renders with --tone-mapping none and checks the centre pixel:
- unlit: colour = sRGB(factor(t)), so t = 0.5 gives sRGB(0.5, 0, 0.5) = (188, 0, 188) (sRGB of 0.5 is
  0.7354 x 255 = 187.5), t = 0 gives (255, 0, 0) and t = 1 gives (0, 0, 255);
- lit: with --ambient 0 and no default light, a white dielectric lit head-on by intensity I gives a
  linear value proportional to I; so the centre is black at t = 0 and brighter at t = 1 than at t = 0.5.
Usage: animated_material_check.py GLSKIN OUT_DIR
"""
import base64
import json
import os
import struct
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_box import read_png  # noqa: E402


def model(path):
    positions = struct.pack("<12f", -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0)
    normals = struct.pack("<12f", *([0, 0, 1] * 4))
    indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    times = struct.pack("<2f", 0, 1)
    colours = struct.pack("<8f", 1, 0, 0, 1, 0, 0, 1, 1)
    intensities = struct.pack("<2f", 0, 2)
    blob = positions + normals + indices + times + colours + intensities
    offsets = [0, 48, 96, 108, 116, 148]
    lengths = [48, 48, 12, 8, 32, 8]
    doc = {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_animation_pointer", "KHR_materials_unlit", "KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 1}]}},
        "scenes": [{"nodes": [0, 1, 2]}],
        "nodes": [{"mesh": 0, "translation": [-1.2, 0, 0]}, {"mesh": 1, "translation": [1.2, 0, 0]},
                  {"extensions": {"KHR_lights_punctual": {"light": 0}}}],  # shines along -Z: head-on
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1]},
                       "extensions": {"KHR_materials_unlit": {}}},
                      {"pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 1}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": m}]}
                   for m in (0, 1)],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n} for o, n in zip(offsets, lengths)],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"},
            {"bufferView": 3, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
            {"bufferView": 4, "componentType": 5126, "count": 2, "type": "VEC4"},
            {"bufferView": 5, "componentType": 5126, "count": 2, "type": "SCALAR"}],
        "animations": [{"name": "fade", "samplers": [{"input": 3, "output": 4}, {"input": 3, "output": 5}],
                        "channels": [
                            {"sampler": 0, "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {
                                "pointer": "/materials/0/pbrMetallicRoughness/baseColorFactor"}}}},
                            {"sampler": 1, "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {
                                "pointer": "/extensions/KHR_lights_punctual/lights/0/intensity"}}}}]}]}
    with open(path, "w") as f:
        json.dump(doc, f)


def centre(glskin, gltf, out, t, x):
    png = os.path.join(out, "t%.2f.png" % t)
    subprocess.run([glskin, "render", gltf, "--time", str(t), "--size", "96x48", "--camera", "0,0,6,0,0,0,40",
                    "--tone-mapping", "none", "--ambient", "0", "--light", "none", "--environment", "none",
                    "--backend", "osmesa",
                    "--output", png, "--overwrite", "--quiet"], check=True)
    w, h, channels, rows = read_png(png)
    i = x * channels
    return tuple(rows[h // 2][i:i + 3])


def main():
    glskin, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    gltf = os.path.join(out, "animated_material.gltf")
    model(gltf)
    ok = True
    expected = {0.0: (255, 0, 0), 0.5: (188, 0, 188), 1.0: (0, 0, 255)}
    for t, want in expected.items():
        got = centre(glskin, gltf, out, t, 35)  # the left quad's centre: x = -1.2 of a 8.74-wide view
        good = all(abs(a - b) <= 1 for a, b in zip(got, want))
        print("unlit quad at t = %.1f: %s, expected %s: %s" % (t, got, want, "ok" if good else "FAIL"))
        ok = ok and good
    lit = [centre(glskin, gltf, out, t, 61)[0] for t in (0.0, 0.5, 1.0)]  # the right quad's centre
    good = lit[0] == 0 and 0 < lit[1] < lit[2]
    print("lit quad red at t = 0, 0.5, 1 (light intensity 0, 1, 2): %s: %s" % (lit, "ok" if good else "FAIL"))
    return 0 if ok and good else 1


if __name__ == "__main__":
    sys.exit(main())
