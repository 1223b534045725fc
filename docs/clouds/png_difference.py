#!/usr/bin/env python3
"""Compares two PNGs of the same size (8-bit RGB or RGBA, not interlaced): prints how many pixels
differ, how many got brighter or darker (sum of RGB), the mean and largest channel difference, and
writes the difference scaled so its largest value is 255 (RGB PNG). Standard library only.

    python3 docs/clouds/png_difference.py A.png B.png DIFF.png
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and color in (2, 6) and interlace == 0, f"{path}: only 8-bit RGB/RGBA, not interlaced"
            bpp = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    rgb = bytearray()
    for r in rows:
        for x in range(w):
            rgb += r[x * bpp:x * bpp + 3]
    return w, h, bytes(rgb)


def write_png(path, w, h, rgb):
    raw = b"".join(b"\x00" + rgb[y * w * 3:(y + 1) * w * 3] for y in range(h))
    chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
                           chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    wa, ha, a = read_png(sys.argv[1])
    wb, hb, b = read_png(sys.argv[2])
    if (wa, ha) != (wb, hb):
        sys.exit(f"sizes differ: {wa}x{ha} and {wb}x{hb}")
    d = [abs(x - y) for x, y in zip(a, b)]
    px = wa * ha
    changed = sum(1 for i in range(0, len(d), 3) if d[i] + d[i + 1] + d[i + 2] > 0)
    brighter = sum(1 for i in range(0, len(a), 3) if sum(a[i:i + 3]) > sum(b[i:i + 3]))
    darker = sum(1 for i in range(0, len(a), 3) if sum(a[i:i + 3]) < sum(b[i:i + 3]))
    peak = max(d) or 1
    print(f"{wa}x{ha}: {changed} of {px} pixels differ ({100.0 * changed / px:.1f}%), {brighter} brighter and {darker} darker "
          f"in the first; channel difference mean {sum(d) / len(d):.2f}, max {max(d)} of 255")
    write_png(sys.argv[3], wa, ha, bytes(min(255, v * 255 // peak) for v in d))


if __name__ == "__main__":
    main()
