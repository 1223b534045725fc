#!/bin/sh
# The flicker of SSLPV's light along the slime scene's camera path, the slime re-polygonised at
# each frame's time by the sandbox (the blobs merge and split):
# 40 frames 0.05 s apart at 160x90 on GL, SSLPV with the accumulation skip 2 (the default) and 0,
# and SSLPV off; brume-sslpv-flicker compares the added light frame to frame. Run from the
# repository root after building brume-sandbox and brume-sslpv-flicker.
set -eu
sb=build/release/sandbox/brume-sandbox
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() { "$sb" --scene slime --headless --size 160x90 --dt 0.05 --frames 40 "$@" >/dev/null 2>&1; }
run --out "$tmp/skip2"
run --set sslpv.skip=0 --out "$tmp/skip0"
run --set sslpv.enabled=false --out "$tmp/off"
build/release/modules/sslpv/brume-sslpv-flicker "$tmp/skip2" "$tmp/skip0" "$tmp/off" 40
