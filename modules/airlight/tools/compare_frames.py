#!/usr/bin/env python3
"""Per-channel 8-bit differences between two captures' frames (frame_NNNN.png in two directories).

usage: compare_frames.py DIR_A DIR_B
Prints, per frame and over all frames, the mean and largest |a - b| in output codes and the share of
channels that differ; the standard library only (zlib), for 8-bit RGB/RGBA PNGs without interlacing.
"""
import os
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace != 0:
                sys.exit(f"{path}: only 8-bit RGB/RGBA, not interlaced")
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    out, prev = bytearray(), bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ft == 1:
                line[i] = (line[i] + a) & 255
            elif ft == 2:
                line[i] = (line[i] + b) & 255
            elif ft == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += line
        prev = line
    rgb = bytearray()
    for i in range(0, len(out), bpp):
        rgb += out[i:i + 3]
    return w, h, rgb


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a_dir, b_dir = sys.argv[1:]
    names = sorted(n for n in os.listdir(a_dir) if n.startswith("frame_") and n[6:10].isdigit() and n.endswith(".png"))
    if not names:
        sys.exit(f"{a_dir}: no frame_NNNN.png")
    total, count, worst, changed = 0, 0, 0, 0
    for n in names:
        wa, ha, a = read_png(os.path.join(a_dir, n))
        wb, hb, b = read_png(os.path.join(b_dir, n))
        if (wa, ha) != (wb, hb):
            sys.exit(f"{n}: sizes differ")
        d = [abs(x - y) for x, y in zip(a, b)]
        s, m, c = sum(d), max(d), sum(1 for v in d if v)
        print(f"{n}: mean {s / len(d):.4f} codes, max {m}, {100.0 * c / len(d):.2f}% of channels differ")
        total, count, worst, changed = total + s, count + len(d), max(worst, m), changed + c
    print(f"all {len(names)} frames: mean {total / count:.4f} codes, max {worst}, {100.0 * changed / count:.2f}% of channels differ")


if __name__ == "__main__":
    main()
