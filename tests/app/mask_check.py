"""--id-mask on a scene written here: one mesh, two quads facing the camera (primitive 0 at z = 0, primitive 1
at z = -1, partly behind the first), seen by a hand-placed camera at z = 5 looking down -Z with
tan(fov_y / 2) = 0.2 on a 200 x 200 image, so f = 500 px and a point (x, y, z) lands on
u = 100 + 500 x / (5 - z), v = 100 - 500 y / (5 - z). The ids are drawn single-sampled, so a pixel holds
the id of the nearest quad covering its centre: the test builds that image from the two projected
rectangles (the corners are chosen so no pixel centre lies within 0.05 px of an edge) and the mask must
equal it pixel for pixel (hence each primitive's area is exact). Against the colour frame's coverage (its
alpha with --background transparent, 4x MSAA): every opaque pixel has an id, every empty pixel has none, and
the pixels between (partial alpha, where the two may disagree) number at most the projected perimeters
plus 4 per rectangle. The id table names each id's node, mesh and primitive; a batch job writes the same
mask bytes.

usage: mask_check.py GLSKIN OUT_DIR"""
import base64
import json
import math
import os
import shutil
import struct
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_check import png_gray16, png_pixels  # noqa: E402

glskin, out = sys.argv[1:3]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
W = H = 200
F = 500.0  # H / (2 tan(fov / 2))
EYE_Z = 5.0
# (x0, x1, y0, y1, z) of each quad.
QUADS = [(-0.803, 0.207, -0.397, 0.403, 0.0), (-0.303, 0.897, -0.653, 0.247, -1.0)]


def write_model(path):
    data, views, accessors, primitives = b"", [], [], []
    for x0, x1, y0, y1, z in QUADS:
        corners = [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]
        positions = b"".join(struct.pack("<3f", *c) for c in corners)
        indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3) + b"\0\0"  # counter-clockwise seen from +Z
        for blob, target in ((positions, 34962), (indices, 34963)):
            views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob), "target": target})
            data += blob
        accessors.append({"bufferView": len(views) - 2, "componentType": 5126, "count": 4, "type": "VEC3",
                          "min": [x0, y0, z], "max": [x1, y1, z]})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5123, "count": 6, "type": "SCALAR"})
        primitives.append({"attributes": {"POSITION": len(accessors) - 2}, "indices": len(accessors) - 1})
    gltf = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
            "nodes": [{"name": "Quads", "mesh": 0}], "meshes": [{"name": "TwoQuads", "primitives": primitives}],
            "buffers": [{"byteLength": len(data),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
            "bufferViews": views, "accessors": accessors}
    with open(path, "w") as f:
        json.dump(gltf, f)


def rect(q):
    """The quad's projected [u0, u1) x [v0, v1)."""
    x0, x1, y0, y1, z = q
    d = EYE_Z - z
    return W / 2 + F * x0 / d, W / 2 + F * x1 / d, H / 2 - F * y1 / d, H / 2 - F * y0 / d


model = os.path.join(out, "quads.gltf")
write_model(model)
rects = [rect(q) for q in QUADS]
for r in rects:
    for edge in r:
        if abs(edge - math.floor(edge) - 0.5) < 0.05:
            sys.exit(f"FAIL: bad test setup: an edge at {edge} px runs through pixel centres")
expected = [[0] * W for _ in range(H)]
for y in range(H):
    for x in range(W):
        for i, (u0, u1, v0, v1) in enumerate(rects):  # nearest first
            if u0 < x + 0.5 < u1 and v0 < y + 0.5 < v1:
                expected[y][x] = i + 1
                break

fov = math.degrees(2 * math.atan(0.2))
args = ["--camera", f"0,0,{EYE_Z},0,0,0,{fov!r}", "--size", f"{W}x{H}", "--background", "transparent",
        "--animation", "none", "--backend", "osmesa", "--quiet"]
subprocess.run([glskin, "render", model, *args, "--output", os.path.join(out, "colour.png"), "--id-mask",
                os.path.join(out, "mask.png")], check=True)
w, h, mask = png_gray16(os.path.join(out, "mask.png"))
if (w, h) != (W, H):
    sys.exit(f"FAIL: the mask is {w}x{h}, not the colour frame's {W}x{H}")
for y in range(H):
    for x in range(W):
        if mask[y][x] != expected[y][x]:
            sys.exit(f"FAIL: mask pixel ({x}, {y}) is {mask[y][x]}, expected {expected[y][x]}")
areas = [sum(row.count(i) for row in mask) for i in (1, 2)]

_, _, channels, colour = png_pixels(os.path.join(out, "colour.png"))
partial = 0
for y in range(H):
    for x in range(W):
        alpha = colour[y][x * channels + 3]
        if alpha == 255 and mask[y][x] == 0:
            sys.exit(f"FAIL: pixel ({x}, {y}) is opaque in the colour frame but has no id")
        if alpha == 0 and mask[y][x] != 0:
            sys.exit(f"FAIL: pixel ({x}, {y}) is empty in the colour frame but has id {mask[y][x]}")
        partial += 0 < alpha < 255
bound = sum(2 * ((u1 - u0) + (v1 - v0)) + 4 for u0, u1, v0, v1 in rects)
if partial > bound:
    sys.exit(f"FAIL: {partial} edge pixels of partial coverage, more than the perimeters' {bound:.0f}")

table = json.load(open(os.path.join(out, "mask_ids.json")))
want = [{"id": 1, "node": 0, "node_name": "Quads", "mesh": 0, "mesh_name": "TwoQuads", "primitive": 0},
        {"id": 2, "node": 0, "node_name": "Quads", "mesh": 0, "mesh_name": "TwoQuads", "primitive": 1}]
if table["ids"] != want:
    sys.exit(f"FAIL: id table {table['ids']}")

# The same render as a batch job: the same mask bytes.
job = {"model": model, "camera": f"0,0,{EYE_Z},0,0,0,{fov!r}", "size": f"{W}x{H}", "background": "transparent",
       "animation": "none", "backend": "osmesa", "output": os.path.join(out, "batch", "colour.png"),
       "id-mask": os.path.join(out, "batch", "mask.png")}
with open(os.path.join(out, "jobs.jsonl"), "w") as f:
    f.write(json.dumps(job) + "\n")
subprocess.run([glskin, "batch", os.path.join(out, "jobs.jsonl"), "--quiet"], check=True)
for name in ("mask.png", "mask_ids.json"):
    if open(os.path.join(out, "batch", name), "rb").read() != open(os.path.join(out, name), "rb").read():
        sys.exit(f"FAIL: the batch job's {name} differs from the render's")
print(f"ok: mask exact (areas {areas[0]} and {areas[1]} px), agrees with the colour coverage but for "
      f"{partial} edge pixels (bound {bound:.0f}), id table and batch output match")
