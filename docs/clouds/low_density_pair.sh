#!/bin/sh
# The cloudscape from its first camera keyframe with and without the low-density segments
# (clouds.low_density), GL headless at 480x270, and their difference. From the repository root,
# after building brume-sandbox:  sh docs/clouds/low_density_pair.sh
set -e
out=$(mktemp -d)
for on in true false; do
  build/release/sandbox/brume-sandbox --scene cloudscape --headless --size 480x270 --frames 1 \
    --set clouds.low_density=$on --out "$out/$on"
done
cp "$out/true/frame_0000.png" docs/clouds/low_density_on.png
cp "$out/false/frame_0000.png" docs/clouds/low_density_off.png
python3 docs/clouds/png_difference.py docs/clouds/low_density_on.png docs/clouds/low_density_off.png \
  docs/clouds/low_density_difference.png
rm -r "$out"
