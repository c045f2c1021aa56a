"""Pose jobs of a batch share their model: a batch of pose jobs on two models, interleaved in the file,
writes exactly the bytes that separate `glskin pose` runs write, and its report says each model was read
once (model_loads 2; loaded_model true on the first job of each model only, as the jobs run model by model).

usage: batch_pose_check.py GLSKIN MODEL_A MODEL_B OUT_DIR"""
import json
import os
import shutil
import subprocess
import sys

glskin, model_a, model_b, out = sys.argv[1:5]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
jobs = [
    (model_a, ["--animation", "wave", "--times", "0,0.3,1.1"]),
    (model_b, ["--animation", "0", "--times", "0.2", "--normals"]),
    (model_a, ["--animation", "curl", "--times", "0.5", "--skinning", "dqs"]),
    (model_a, ["--animation", "none"]),
    (model_b, ["--animation", "1", "--times", "0,0.4"]),
]
lines = []
for i, (model, args) in enumerate(jobs):
    job = {"command": "pose", "model": model, "output": f"batch/pose_{i}.json"}
    for k in range(len(args)):
        if args[k].startswith("--"):
            takes_value = k + 1 < len(args) and not args[k + 1].startswith("--")
            job[args[k][2:]] = args[k + 1] if takes_value else True
    lines.append(json.dumps(job))
    subprocess.run([glskin, "pose", model, *args, "--output", os.path.join(out, f"alone_{i}.json")], check=True)
with open(os.path.join(out, "jobs.jsonl"), "w") as f:
    f.write("\n".join(lines) + "\n")
subprocess.run([glskin, "batch", "jobs.jsonl", "--quiet", "--report", "report.json"], cwd=out, check=True,
               timeout=120)
for i in range(len(jobs)):
    batch = open(os.path.join(out, f"batch/pose_{i}.json"), "rb").read()
    alone = open(os.path.join(out, f"alone_{i}.json"), "rb").read()
    if batch != alone:
        sys.exit(f"FAIL: job {i}'s output differs from a separate `glskin pose` run")
report = json.load(open(os.path.join(out, "report.json")))
loads = [j["loaded_model"] for j in report["jobs"]]
if report["summary"]["model_loads"] != 2 or loads != [True, True, False, False, False]:
    sys.exit(f"FAIL: model_loads {report['summary']['model_loads']}, per job {loads}: expected 2 and "
             "[True, True, False, False, False]")
print("ok: 5 pose jobs on 2 models: same bytes as separate runs, 2 model loads")
