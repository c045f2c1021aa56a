"""The pipelined frame loop (pixel-buffer read back one frame late, PNGs written on a worker thread) writes
exactly the files of the synchronous loop (--no-pipeline), byte for byte and under the same names; and the
user cache of program binaries and mipmaps (GLSKIN_CACHE_DIR) changes no byte either: cold, warm, with its
entries damaged (ignored and rewritten), and turned off.

usage: pipeline_check.py GLSKIN ANIMATED_MODEL TEXTURED_MODEL OUT_DIR"""
import filecmp
import os
import re
import shutil
import subprocess
import sys


def render(glskin, model, out, extra, env=None, frames="12", size="96x96"):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [glskin, "render", model] + (["--frames", frames] if frames else []) + [
        "--size", size, "--backend", "egl", "--quiet", "--output", os.path.join(out, "f_%03d.png")] + extra
    run = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {run.returncode}: {run.stderr}")
    return run.stdout


def mipmap_counts(timings):
    m = re.search(r"mipmaps [0-9.]+: (\d+) from the cache, (\d+) generated", timings)
    if not m:
        sys.exit(f"FAIL: --timings does not report the mipmaps: {timings!r}")
    return int(m.group(1)), int(m.group(2))


def same_files(a, b, what):
    names_a, names_b = sorted(os.listdir(a)), sorted(os.listdir(b))
    if names_a != names_b:
        sys.exit(f"FAIL: {what}: other files: {names_a} vs {names_b}")
    differ = [n for n in names_a if not filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False)]
    if differ:
        sys.exit(f"FAIL: {what}: {len(differ)} files differ, first {differ[0]}")
    return names_a


def main():
    glskin, animated, textured, out = sys.argv[1:5]
    env = dict(os.environ, GLSKIN_CACHE_DIR=os.path.join(out, "cache"))
    shutil.rmtree(out, ignore_errors=True)

    # 12 frames of a moving model, and the contact sheet (a sink that keeps every frame) with them.
    render(glskin, animated, os.path.join(out, "pipelined"), [], env)
    render(glskin, animated, os.path.join(out, "sync"), ["--no-pipeline"], env)
    names = same_files(os.path.join(out, "pipelined"), os.path.join(out, "sync"), "pipelined vs --no-pipeline")
    frames = [n for n in names if not n.endswith("_sheet.png")]
    if len(frames) != 12 or len(names) != 13:
        sys.exit(f"FAIL: expected 12 frames and a sheet, got {names}")
    # The check means something only if the frames differ from each other (a loop one frame late that
    # handed over the wrong pixels would then show).
    first = open(os.path.join(out, "sync", frames[0]), "rb").read()
    if all(open(os.path.join(out, "sync", n), "rb").read() == first for n in frames[1:]):
        sys.exit("FAIL: every frame is the same picture: the comparison proves nothing")
    # One frame only: the ring holds it until the loop ends.
    render(glskin, animated, os.path.join(out, "one_p"), ["--time", "0.4"], env, frames=None)
    render(glskin, animated, os.path.join(out, "one_s"), ["--time", "0.4", "--no-pipeline"], env, frames=None)
    same_files(os.path.join(out, "one_p"), os.path.join(out, "one_s"), "one frame")

    # Mipmapped textures, minified (64 x 64): cache cold (entries made), warm (entries read), damaged.
    cache = env["GLSKIN_CACHE_DIR"]
    shutil.rmtree(cache, ignore_errors=True)
    args = ["--no-contact-sheet", "--timings"]
    render(glskin, textured, os.path.join(out, "tex_nocache"), args,
           dict(os.environ, GLSKIN_CACHE_DIR="none"), frames="2", size="64x64")
    cold = render(glskin, textured, os.path.join(out, "tex_cold"), args, env, frames="2", size="64x64")
    entries = {kind: sorted(os.listdir(os.path.join(cache, kind)))
               for kind in ("programs", "mipmaps") if os.path.isdir(os.path.join(cache, kind))}
    if not entries.get("mipmaps"):
        sys.exit(f"FAIL: the cold run stored no mipmaps: {entries}")
    warm = render(glskin, textured, os.path.join(out, "tex_warm"), args, env, frames="2", size="64x64")
    # What --timings says each run did: the cold one generated the mipmaps, the warm one read them all.
    cold_mips, warm_mips = mipmap_counts(cold), mipmap_counts(warm)
    if cold_mips[0] != 0 or cold_mips[1] < 1 or warm_mips[0] != cold_mips[1] or warm_mips[1] != 0:
        sys.exit(f"FAIL: mipmaps (from the cache, generated): cold {cold_mips}, warm {warm_mips}")
    originals = {(k, n): open(os.path.join(cache, k, n), "rb").read() for k, f in entries.items() for n in f}
    for kind, files in entries.items():
        for i, name in enumerate(files):
            path = os.path.join(cache, kind, name)
            data = open(path, "rb").read()
            # Alternately truncated and with one byte of the payload flipped.
            damaged = data[: len(data) // 2] if i % 2 == 0 else data[:-1] + bytes([data[-1] ^ 0xFF])
            open(path, "wb").write(damaged)
    damaged_run = render(glskin, textured, os.path.join(out, "tex_damaged"), args, env, frames="2",
                         size="64x64")
    for run in ("tex_cold", "tex_warm", "tex_damaged"):
        same_files(os.path.join(out, "tex_nocache"), os.path.join(out, run), f"textured, cache {run[4:]}")
    if "invalid ignored" not in damaged_run:
        sys.exit(f"FAIL: the damaged entries were not reported as ignored: {damaged_run!r}")
    # The damaged mipmap entries were replaced by whole ones, the same bytes as the cold run's.
    for (kind, name), data in originals.items():
        if kind == "mipmaps" and open(os.path.join(cache, kind, name), "rb").read() != data:
            sys.exit(f"FAIL: {kind}/{name} was not rewritten whole after it was damaged")
    print(f"ok: {len(names)} files identical pipelined and synchronous; textured frames identical with the "
          f"cache off, cold, warm and damaged ({sum(len(f) for f in entries.values())} entries)")


main()
