#!/bin/sh
# The light-volume pictures of docs/light_volumes: the cathedral (sun and spot light, both shadowed)
# on GL at 320x180, exact HG at g = 0, 0.5, 0.9 with light volumes, and g = 0.5 without them (the
# airlight's unshadowed point-light in-scatter only: no shafts); at g = 0.5 the same view ray marched
# (light-volumes.method=raymarch, midpoint rule, not jittered) at 32, 128 and 400 samples per shadow
# face beside the light volumes at mesh step 1 (exact for the shadow map's mesh) and at the auto step;
# the fan (a spot light down through its blades: slatted shafts) and the cage (a point lamp inside
# bars: radial shafts), each also as the light-volume mesh's wireframe (light-volumes.debug =
# wireframe).
# Run from the repository root.
set -e
exe=${1:-build/release/sandbox/brume-sandbox}
out=docs/light_volumes
tmp=$(mktemp -d)
shot_scene() {  # scene, name, extra arguments
  scene=$1; name=$2; shift 2
  "$exe" --headless --scene "$scene" --frames 1 --size 320x180 --out "$tmp/$name" --set medium.phase=exact "$@" >/dev/null
  cp "$tmp/$name/frame_0000.png" "$out/$name.png"
}
shot() { shot_scene cathedral "$@"; }
shot cathedral_g0 --set light-volumes.enabled=true --set medium.g=0
shot cathedral_g05 --set light-volumes.enabled=true --set medium.g=0.5
shot cathedral_g09 --set light-volumes.enabled=true --set medium.g=0.9
shot cathedral_g05_off --set light-volumes.enabled=false --set medium.g=0.5
shot cathedral_exact_step1 --set light-volumes.enabled=true --set medium.g=0.5 --set light-volumes.mesh_step=1
for n in 32 128 400; do
  shot cathedral_march$n --set light-volumes.enabled=true --set medium.g=0.5 --set light-volumes.method=raymarch \
    --set light-volumes.march_samples=$n
done
shot_scene fan fan --set light-volumes.enabled=true
# The wireframes at 640x360 from 256^2 maps at mesh step 8 (32 cells per face side), so the edges stay apart.
wire="--size 640x360 --shadow-cap 256 --set light-volumes.enabled=true --set light-volumes.debug=wireframe --set light-volumes.mesh_step=8"
shot_scene fan fan_wireframe $wire
shot_scene cage cage --set light-volumes.enabled=true
shot_scene cage cage_wireframe $wire
# The cathedral's camera path with the god rays on, every 5 s (0, 5, 10, 15, 20 s: the walk up the
# aisle, the stop, the look up at the windows, the look along the vault).
"$exe" --headless --scene cathedral --frames 5 --dt 5 --size 320x180 --out "$tmp/path" --set medium.phase=exact \
  --set light-volumes.enabled=true >/dev/null
for k in 0 1 2 3 4; do cp "$tmp/path/frame_000$k.png" "$out/cathedral_path_t$((k * 5)).png"; done
rm -rf "$tmp"
