#!/usr/bin/env bash
# docs/images/noise-zoom.png: one gradient noise on builtin:plane seen from 3.6, 1.8 and 0.9 units
# (zoom 1, 2, 4), above in space: object, below in space: screen (grey: one channel). Object space's grain grows with
# the zoom; screen space keeps its size on screen. Usage: bench/noise_zoom/render-figure.sh [BUILD]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build}/bin"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The same grain at zoom 1: 24 cycles per view height is 17.6 per radius (the plane's is sqrt(2);
# the view is 2 tan(15 deg) 3.6 = 1.93 units high).
for space in object screen; do
  frequency=$([ "$space" = object ] && echo 17.6 || echo 24)
  cat > "$tmp/$space.yaml" <<STYLE
stylc: 1
lights: { key: { azimuth: 0, elevation: 0 } }
noise: { grain: { type: gradient, frequency: $frequency, octaves: 1, seed: 3, space: $space } }
layers:
  - behavior: texture(diffuse(key), grain)
STYLE
  for d in 3.6 1.8 0.9; do
    "$bin/stylrun" "$tmp/$space.yaml" --mesh builtin:plane --camera 0,0,$d --size 160x160 -o "$tmp/$space-$d.png"
  done
done
oiiotool "$tmp"/object-{3.6,1.8,0.9}.png "$tmp"/screen-{3.6,1.8,0.9}.png --mosaic:pad=4 3x2 --ch R -o "$root/docs/images/noise-zoom.png"
