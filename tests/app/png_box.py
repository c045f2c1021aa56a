#!/usr/bin/env python3
"""Renders one frame with `glskin render` and checks where the model landed in the image.

Usage: png_box.py GLSKIN OUT.png WIDTH HEIGHT X0 X1 Y0 Y1 -- RENDER ARGS...

The PNG is decoded here with zlib alone (no code shared with glskin). The box is the smallest
rectangle holding every pixel that differs from the top-left (background) pixel: columns X0..X1-1
and rows Y0..Y1-1, top row 0. Edges may be off by one pixel (coverage at exactly half a pixel).
"""
import struct
import subprocess
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, chunk = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
    width, height, depth, colour, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace != 0:
        raise SystemExit(f"{path}: only 8-bit RGB/RGBA, non-interlaced PNGs are read here")
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        filter_type = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            up_left = previous[i - channels] if i >= channels else 0
            if filter_type == 1:
                line[i] = (line[i] + left) & 255
            elif filter_type == 2:
                line[i] = (line[i] + up) & 255
            elif filter_type == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif filter_type == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                predictor = left if pa <= pb and pa <= pc else (up if pb <= pc else up_left)
                line[i] = (line[i] + predictor) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def main():
    if len(sys.argv) < 10 or sys.argv[9] != "--":
        raise SystemExit(__doc__)
    glskin, out = sys.argv[1], sys.argv[2]
    want_w, want_h, x0, x1, y0, y1 = (int(v) for v in sys.argv[3:9])
    render = [glskin, "render", *sys.argv[10:], "--output", out, "--overwrite", "--quiet"]
    result = subprocess.run(render, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"{' '.join(render)} failed ({result.returncode}): {result.stderr.strip()}")
    width, height, channels, rows = read_png(out)
    if (width, height) != (want_w, want_h):
        raise SystemExit(f"image is {width}x{height}, expected {want_w}x{want_h}")
    background = rows[0][:channels]
    xs, ys = [], []
    for y, row in enumerate(rows):
        for x in range(width):
            if row[x * channels:(x + 1) * channels] != background:
                xs.append(x)
                ys.append(y)
    if not xs:
        raise SystemExit("the image is all background")
    got = (min(xs), max(xs) + 1, min(ys), max(ys) + 1)
    want = (x0, x1, y0, y1)
    print(f"box x {got[0]}..{got[1]} y {got[2]}..{got[3]} (expected x {x0}..{x1} y {y0}..{y1})")
    if any(abs(g - w) > 1 for g, w in zip(got, want)):
        raise SystemExit("the model is not where the camera puts it")


if __name__ == "__main__":
    main()
