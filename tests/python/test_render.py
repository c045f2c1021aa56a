"""glskin.render() against `glskin render --time T` on the same file, clip, size, camera and options: the same
renderer on llvmpipe, so the pixels must be identical (the PNG is decoded here with zlib, independently of
glskin's image code)."""
import json
import os
import struct
import subprocess
import zlib

import numpy as np
import pytest

import glskin
from test_glskin import GLSKIN, HUMANOID


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour = header[:4]
    assert depth == 8 and colour in (2, 6)
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    out = np.zeros((height, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=y * (stride + 1) + 1).astype(np.int32)
        if kind == 0:
            cur = row
        elif kind == 2:  # Up
            cur = (row + prev) & 255
        else:  # Sub, Average, Paeth: byte by byte (PNG spec, 9.2)
            cur = np.zeros(stride, dtype=np.int32)
            for i in range(stride):
                a = cur[i - channels] if i >= channels else 0
                b, c = prev[i], prev[i - channels] if i >= channels else 0
                if kind == 1:
                    p = a
                elif kind == 3:
                    p = (a + b) // 2
                else:
                    pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                    p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[i] = (row[i] + p) & 255
        out[y] = cur
        prev = cur
    return out.reshape(height, width, channels).astype(np.uint8)


@pytest.fixture(scope="module")
def humanoid():
    return glskin.load(HUMANOID)


@pytest.mark.parametrize("clip,time,camera,kwargs,args", [
    ("wave", 1.0, "auto", {}, []),
    ("walk", 0.25, "3.2,1.1,1.4,0,0.85,0.3,35", {}, []),
    (None, 0.5, "auto", {"crossfade": "idle,wave,0,1"}, ["--crossfade", "idle,wave,0,1"]),
])
def test_render_matches_glskin_render(humanoid, tmp_path, clip, time, camera, kwargs, args):
    image = glskin.render(humanoid, clip, time, size=(96, 80), camera=camera, **kwargs)
    assert image.shape == (80, 96, 4) and image.dtype == np.uint8
    png = tmp_path / "frame.png"
    cli = [GLSKIN, "render", HUMANOID, "--time", str(time), "--size", "96x80", "--camera", camera, "--output",
           str(png), "--no-contact-sheet", "--quiet"] + (["--animation", clip] if clip else []) + args
    subprocess.run(cli, check=True)
    expected = read_png(str(png))
    np.testing.assert_array_equal(image[:, :, :3], expected[:, :, :3])
    # Not an empty frame: the character covers part of it, the background the rest.
    background = image[0, 0, :3]
    covered = np.any(image[:, :, :3] != background, axis=2).mean()
    assert 0.03 < covered < 0.8


def test_render_errors(humanoid):
    with pytest.raises(ValueError, match="seven numbers|camera"):
        glskin.render(humanoid, "walk", 0.0, size=(32, 32), camera="1,2,3")
    with pytest.raises(ValueError, match="size"):
        glskin.render(humanoid, "walk", 0.0, size=(0, 32))
    with pytest.raises(ValueError, match="backend"):
        glskin.render(humanoid, "walk", 0.0, size=(32, 32), backend="vulkan")


def assert_close(got, want, what, tol=1e-5):
    if isinstance(want, list):
        assert isinstance(got, list) and len(got) == len(want), what
        for i, (g, w) in enumerate(zip(got, want)):
            assert_close(g, w, f"{what}[{i}]", tol)
    else:
        assert abs(got - want) <= tol * max(1.0, abs(want)), f"{what}: {got} != {want}"


# From the character's left side, so its right arm and leg are behind its body (occluded); and a
# cross-fade, to check that the pose options reach the annotations too.
@pytest.mark.parametrize("clip,time,camera,kwargs,args", [
    ("wave", 1.0, "3.5,1.0,0.0,0,0.9,0,35", {}, []),
    (None, 0.5, "1.5,1.6,3.0,0,0.9,0,40", {"crossfade": "idle,wave,0,1"}, ["--crossfade", "idle,wave,0,1"]),
])
def test_render_annotations_match_glskin_render(humanoid, tmp_path, clip, time, camera, kwargs, args):
    image, annotations = glskin.render(humanoid, clip, time, size=(96, 80), camera=camera, annotations=True,
                                       **kwargs)
    assert image.shape == (80, 96, 4)
    path = tmp_path / "annotations.json"
    cli = [GLSKIN, "render", HUMANOID, "--time", str(time), "--size", "96x80", "--camera", camera,
           "--annotations", str(path), "--output", str(tmp_path / "frame.png"), "--quiet"] + \
        (["--animation", clip] if clip else []) + args
    subprocess.run(cli, check=True)
    reference = json.load(open(path))
    frame = reference["frames"][0]
    for key in ("K", "R", "t", "view", "projection", "fov_y_degrees"):
        assert_close(annotations["camera"][key], frame["camera"][key], f"camera {key}")
    assert len(annotations["joints"]) == len(frame["joints"]) == len(reference["joints"])
    for got, want, header in zip(annotations["joints"], frame["joints"], reference["joints"]):
        assert (got["node"], got["name"]) == (header["node"], header["name"])
        assert got["visibility"] == want["visibility"], header["name"]
        assert set(got) - {"node", "name"} == set(want), header["name"]
        for key in set(want) - {"visibility"}:
            assert_close(got[key], want[key], f"{header['name']} {key}")
    assert_close(annotations["bbox"], frame["bbox"], "bbox")
    flags = {j["visibility"] for j in annotations["joints"]}
    assert "in_image" in flags
    if clip == "wave":
        assert "occluded" in flags  # the far side of the body
