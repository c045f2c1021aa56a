#!/usr/bin/python3
"""Writes an equirectangular Radiance HDR (run-length encoded RGBE) of a procedural sky: a blue gradient, a
grey ground and a small bright sun, W x W/2. For measuring `glskin render --environment FILE.hdr --timings`
(the prefiltering of a 1k map) without a download. Usage: make_test_hdr.py OUT.hdr [WIDTH=1024]"""
import math
import sys

import numpy as np


def rgbe(rgb):
    """float (..., 3) -> RGBE bytes (..., 4), as Greg Ward's float2rgbe (mantissa m x 2^(e - 136))."""
    v = rgb.max(axis=-1)
    mantissa, exponent = np.frexp(v)
    scale = np.where(v > 1e-32, mantissa * 256.0 / np.maximum(v, 1e-32), 0.0)
    out = np.zeros(rgb.shape[:-1] + (4,), dtype=np.uint8)
    out[..., :3] = np.clip(rgb * scale[..., None], 0, 255).astype(np.uint8)
    out[..., 3] = np.where(v > 1e-32, exponent + 128, 0).astype(np.uint8)
    return out


def rle_plane(values):
    """One scanline plane in the "new" RLE: runs of >= 3 equal bytes, literals of up to 128 between."""
    out, i, n = bytearray(), 0, len(values)
    while i < n:
        run = 1
        while i + run < n and run < 127 and values[i + run] == values[i]:
            run += 1
        if run >= 3:
            out += bytes([128 + run, values[i]])
            i += run
            continue
        start = i
        while i < n and i - start < 128 and not (i + 2 < n and values[i] == values[i + 1] == values[i + 2]):
            i += 1
        out += bytes([i - start]) + bytes(values[start:i])
    return out


def main():
    path, width = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 1024
    height = width // 2
    v, u = np.meshgrid((np.arange(height) + 0.5) / height, (np.arange(width) + 0.5) / width, indexing="ij")
    theta, phi = v * math.pi, (u - 0.5) * 2 * math.pi
    d = np.stack([np.sin(theta) * np.sin(phi), np.cos(theta), -np.sin(theta) * np.cos(phi)], axis=-1)
    y = d[..., 1:2]
    sky = np.where(y > 0, np.array([0.25, 0.45, 0.9]) * (0.4 + 0.6 * y), np.array([0.18, 0.16, 0.14]))
    sun = np.array([0.4, 0.7, 0.59]) / np.linalg.norm([0.4, 0.7, 0.59])
    sky = sky + np.array([400.0, 380.0, 340.0]) * (d @ sun > math.cos(math.radians(1.5)))[..., None]
    pixels = rgbe(sky)
    with open(path, "wb") as f:
        f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (height, width))
        for row in pixels:
            f.write(bytes([2, 2, width >> 8, width & 255]))
            for c in range(4):
                f.write(rle_plane(row[:, c].tobytes()))


if __name__ == "__main__":
    main()
