"""--annotations' "occluded" flag against an independent ray cast: `glskin pose` gives the skinned vertices
and the joints' world positions, the file (read by pose_reference.py's own reader) the triangles and the
skin weights. For every joint in the image the script casts the ray from the eye through the joint, takes
the nearest triangle it hits (Moller-Trumbore), and works out the tolerance as the annotations document
it, at the centre of the pixel holding the joint (r = the largest distance from the joint to a vertex whose largest weight is the joint's, a joint with
none taking the largest r of its parent and child joints, plus 1% of the skinned vertices' bounding-box
diagonal): the joint is occluded when that hit is nearer than the joint by more than the tolerance.
A camera high above the tentacle (rest pose) looks down its length: the tip joint is in front, the joints
below it are behind the tip; a side view sees every joint. Each expectation must hold with a margin of
0.05 m, so the pixel-centre sampling of the depth cannot decide it.

usage: occlusion_check.py GLSKIN MODEL OUT_DIR"""
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pose_reference import accessor, load  # noqa: E402

glskin, model, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
W = H = 120
doc, buffers = load(model)


def sub(a, b): return [a[i] - b[i] for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def length(a): return math.sqrt(dot(a, a))


def ray_hit(origin, direction, a, b, c):
    """Moller-Trumbore: the ray parameter of the hit, or None."""
    e1, e2 = sub(b, a), sub(c, a)
    p = cross(direction, e2)
    det = dot(e1, p)
    if abs(det) < 1e-12:
        return None
    s = sub(origin, a)
    u = dot(s, p) / det
    if u < 0 or u > 1:
        return None
    q = cross(s, e1)
    v = dot(direction, q) / det
    if v < 0 or u + v > 1:
        return None
    t = dot(e2, q) / det
    return t if t > 1e-9 else None


pose = json.loads(subprocess.run([glskin, "pose", model, "--animation", "none"], check=True,
                                 capture_output=True, text=True).stdout)["frames"][0]
joint_world = {n: pose["nodes"][n][12:15] for s in doc["skins"] for n in s["joints"]}
triangles, reach, all_positions = [], {n: 0.0 for n in joint_world}, []
for m in pose["meshes"]:
    prim = doc["meshes"][m["mesh"]]["primitives"][m["primitive"]]
    xs = m["positions"]
    positions = [xs[k:k + 3] for k in range(0, len(xs), 3)]
    all_positions += positions
    indices = [i[0] for i in accessor(doc, buffers, prim["indices"])]
    triangles += [[positions[indices[k + i]] for i in range(3)] for k in range(0, len(indices), 3)]
    if m["skin"] is None:
        continue
    skin_joints = doc["skins"][m["skin"]]["joints"]
    for p, js, ws in zip(positions, accessor(doc, buffers, prim["attributes"]["JOINTS_0"]),
                         accessor(doc, buffers, prim["attributes"]["WEIGHTS_0"])):
        best = max(range(4), key=lambda k: (ws[k], -k))  # the first of the largest weights
        joint = skin_joints[int(js[best])]
        reach[joint] = max(reach[joint], length(sub(p, joint_world[joint])))
parent = {c: i for i, n in enumerate(doc["nodes"]) for c in n.get("children", [])}
filled = {}
for j in joint_world:
    neighbours = [k for k in joint_world if parent.get(k) == j or parent.get(j) == k]
    filled[j] = reach[j] if reach[j] > 0 else max([reach[k] for k in neighbours] + [0.0])
size = length(sub([max(p[i] for p in all_positions) for i in range(3)],
                  [min(p[i] for p in all_positions) for i in range(3)]))


def check(name, eye, target, fov):
    ann = os.path.join(out, name + ".json")
    subprocess.run([glskin, "render", model, "--quiet", "--backend", "osmesa", "--size", f"{W}x{H}",
                    "--camera", ",".join(str(v) for v in eye + target + [fov]), "--animation", "none",
                    "--annotations", ann, "--output", os.path.join(out, name + ".png")], check=True)
    a = json.load(open(ann))
    forward = sub(target, eye)
    forward = [x / length(forward) for x in forward]
    right = cross(forward, [0, 1, 0])
    right = [x / length(right) for x in right]
    R = [right, cross(forward, right), forward]  # OpenCV: x right, y down, z forward
    t = [-dot(r, eye) for r in R]
    f = H / (2 * math.tan(math.radians(fov) / 2))
    flags = {}
    for joint, entry in zip(a["joints"], a["frames"][0]["joints"]):
        n, label = joint["node"], joint["name"]
        world = joint_world[n]
        depth = dot(sub(world, eye), forward)
        # The depth image is sampled at the centre of the pixel that holds the joint: the ray through it.
        c = [dot(R[i], world) + t[i] for i in range(3)]
        u, v = f * c[0] / c[2] + W / 2, f * c[1] / c[2] + H / 2
        x, y = math.floor(u) + 0.5, math.floor(v) + 0.5
        ray = [sum(R[k][i] * ((x - W / 2) / f, (y - H / 2) / f, 1.0)[k] for k in range(3)) for i in range(3)]
        hits = [h for tri in triangles if (h := ray_hit(eye, ray, *tri)) is not None]
        surface = min(hits) if hits else 0.0  # the ray's forward component is 1: t is the depth
        tolerance = filled[n] + 0.01 * size
        if abs(entry["tolerance"] - tolerance) > 1e-4 * size:
            sys.exit(f"FAIL: {name}: {label} tolerance {entry['tolerance']}, expected {tolerance}")
        gap = depth - surface if hits else -math.inf
        if abs(gap - tolerance) < 0.05:
            sys.exit(f"FAIL: {name}: {label} is within 0.05 m of the threshold; move the camera")
        if hits and abs(entry["surface_depth"] - surface) > 0.01 * size:
            sys.exit(f"FAIL: {name}: {label}: rendered surface at {entry['surface_depth']}, ray hit at {surface}")
        want = "occluded" if gap > tolerance else "in_image"
        if entry["visibility"] != want:
            sys.exit(f"FAIL: {name}: {label} is {entry['visibility']}, expected {want} (joint at {depth:.3f} m, "
                     f"surface at {surface:.3f} m, tolerance {tolerance:.3f} m)")
        flags[label] = want
    return flags


top = check("top", [0.3, 7.0, 0.4], [0.0, 0.0, 0.0], 30.0)
if top.get("Joint4") != "in_image" or top.get("Joint3") != "occluded" or top.get("Joint0") != "occluded":
    sys.exit(f"FAIL: from above: {top}, expected the tip joint in front and the joints below it occluded")
side = check("side", [0.0, 1.6, 8.0], [0.0, 1.6, 0.0], 40.0)
if set(side.values()) != {"in_image"}:
    sys.exit(f"FAIL: from the side: {side}, expected every joint in the image")
print(f"ok: from above {top}; from the side every joint visible")
