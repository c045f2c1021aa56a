#!/usr/bin/env python3
"""Checks on `glskin pose` output for the IK and blending options.

  pose_check.py tip GLSKIN MODEL NODE X,Y,Z TOLERANCE POSE_ARGS...
      the world position of node NODE (its matrix's translation) is X,Y,Z within TOLERANCE, every frame
  pose_check.py same GLSKIN MODEL "ARGS_A" "ARGS_B" TOLERANCE
      two invocations give the same node matrices and skinned positions within TOLERANCE
"""
import json
import shlex
import subprocess
import sys


def pose(glskin, model, args):
    out = subprocess.run([glskin, "pose", model] + args, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def flat(doc):
    values = []
    for frame in doc["frames"]:
        for m in frame["nodes"]:
            values.extend(m or [])
        for mesh in frame["meshes"]:
            values.extend(mesh["positions"])
    return values


def main():
    mode = sys.argv[1]
    if mode == "tip":
        glskin, model, node, target, tolerance = sys.argv[2:7]
        target = [float(v) for v in target.split(",")]
        doc = pose(glskin, model, sys.argv[7:])
        worst = 0.0
        for frame in doc["frames"]:
            m = frame["nodes"][int(node)]
            worst = max(worst, max(abs(m[12 + i] - target[i]) for i in range(3)))
        print("tip of node %s: max distance to %s per axis %.3g (tolerance %s)" % (node, target, worst, tolerance))
        return 0 if worst <= float(tolerance) else 1
    if mode == "same":
        glskin, model, args_a, args_b, tolerance = sys.argv[2:7]
        a, b = flat(pose(glskin, model, shlex.split(args_a))), flat(pose(glskin, model, shlex.split(args_b)))
        if len(a) != len(b):
            print("different sizes: %d vs %d" % (len(a), len(b)))
            return 1
        worst = max(abs(x - y) for x, y in zip(a, b))
        print("'%s' vs '%s': %d numbers, max difference %.3g (tolerance %s)" % (args_a, args_b, len(a), worst, tolerance))
        return 0 if worst <= float(tolerance) else 1
    print("unknown mode " + mode)
    return 2


if __name__ == "__main__":
    sys.exit(main())
