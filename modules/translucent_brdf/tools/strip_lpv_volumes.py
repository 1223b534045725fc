#!/usr/bin/env python3
"""Copies a binary glTF (.glb) without its BRUME_media LpvVolumes.

A translucent pixel inside an LpvVolume is SSLPV's; the translucent scene's one volume covers every
piece, so the sandbox shows BRDF-SSS on that scene only once the volume is gone:

  brume-sandbox --scene translucent --export tr.glb
  strip_lpv_volumes.py tr.glb tr_no_lpv.glb
  brume-sandbox --scene tr_no_lpv.glb --camera-path docs/translucent_brdf/translucent_camera_path.json ...
"""
import json
import struct
import sys

GLB_MAGIC = 0x46546C67
JSON_CHUNK = 0x4E4F534A


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: strip_lpv_volumes.py IN.glb OUT.glb\n")
        return 2
    data = open(argv[1], "rb").read()
    if len(data) < 20:
        sys.stderr.write(f"{argv[1]}: {len(data)} bytes, shorter than a glb header\n")
        return 1
    magic, version, _ = struct.unpack("<III", data[:12])
    chunk_len, chunk_type = struct.unpack("<II", data[12:20])
    if magic != GLB_MAGIC or version != 2 or chunk_type != JSON_CHUNK or 20 + chunk_len > len(data):
        sys.stderr.write(f"{argv[1]}: not a glTF 2.0 binary with a JSON first chunk\n")
        return 1
    gltf = json.loads(data[20:20 + chunk_len])
    media = gltf.get("extensions", {}).get("BRUME_media")
    removed = len(media.get("lpvVolumes", [])) if media else 0
    if media:
        media["lpvVolumes"] = []
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)  # chunks are 4-byte aligned; JSON pads with spaces
    rest = data[20 + chunk_len:]
    out = struct.pack("<III", GLB_MAGIC, 2, 20 + len(text) + len(rest)) + struct.pack("<II", len(text), JSON_CHUNK)
    with open(argv[2], "wb") as f:
        f.write(out + text + rest)
    print(f"{argv[2]}: {removed} LpvVolume(s) removed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
