#!/bin/sh
# Regenerates the pictures of docs/sslpv (GL, headless): the translucent scene from the front (the
# back light shines through the pieces) and from the side, with SSLPV on and off, the grid's debug
# view, and a strip of slime frames. Run from the repository root after building brume-sandbox.
set -eu
sb=build/release/sandbox/brume-sandbox
out=docs/sslpv
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Frames at t = 0 (front) and t = 10 s (side) of the scene's camera path.
for mode in on off grid; do
  case $mode in
    on) set -- ;;
    off) set -- --set sslpv.enabled=false ;;
    grid) set -- --set sslpv.debug_view=grid ;;
  esac
  "$sb" --scene translucent --headless --size 640x360 --dt 10 --frames 2 "$@" --out "$tmp/tr_$mode" >/dev/null
  cp "$tmp/tr_$mode/frame_0000.png" "$out/translucent_front_$mode.png"
  cp "$tmp/tr_$mode/frame_0001.png" "$out/translucent_side_$mode.png"
done
# The slime: four frames 1.5 s apart along its camera path (the blobs merge and split).
"$sb" --scene slime --headless --size 320x180 --dt 1.5 --frames 4 --out "$tmp/slime" >/dev/null
for i in 0 1 2 3; do cp "$tmp/slime/frame_000$i.png" "$out/slime_$i.png"; done
# The subjects (jade statue, thin ear, veined block; lit from behind and from the side; SSLPV off and
# on) and the slime rebuilt at t = 0..5 s (the sandbox draws the slime's t = 0 mesh only).
build/release/modules/sslpv/brume-sslpv-pictures "$out" >/dev/null
# The grid debug views on the translucent scene's first frame (the statue is in the volume) and the
# slime's band-1 directions, at exposure 1 (the views' colours are in [0, 1]).
for v in cells flux sh_lobes; do
  "$sb" --scene translucent --headless --size 320x180 --frames 1 --exposure 1 --set sslpv.debug_view=$v --out "$tmp/dbg_$v" >/dev/null
  cp "$tmp/dbg_$v/frame_0000.png" "$out/debug_$v.png"
done
"$sb" --scene slime --headless --size 320x180 --frames 1 --exposure 1 --set sslpv.debug_view=sh_lobes --out "$tmp/dbg_slime" >/dev/null
cp "$tmp/dbg_slime/frame_0000.png" "$out/debug_slime_sh_lobes.png"
