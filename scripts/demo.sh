#!/usr/bin/env bash
# `make demo`: compiles every example style into out/ (GLSL, SPIR-V, atlas, manifest) and, when
# the runtime is built, renders one of them.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
STYLC="$BUILD/bin/stylc"
mkdir -p out
for style in styles/*.yaml; do
  name=$(basename "$style" .yaml)
  "$STYLC" "$style" -o "out/$name.glsl"
  "$STYLC" "$style" --target spirv -O -o "out/$name.spv" --manifest "out/$name.spv.json" --atlas "out/$name.spv.atlas.png"
  echo "stylc: $style -> out/$name.glsl out/$name.spv out/$name.json"
done
if [ -x "$BUILD/bin/stylrun" ]; then
  "$BUILD/bin/stylrun" styles/toon.yaml --mesh builtin:knot --size 512x512 --background '#26262e' --validate \
    -o out/demo.png
  "$BUILD/bin/stylrun" styles/metallic.yaml --mesh builtin:torus --size 192x192 --background '#26262e' \
    --frames 8 --orbit light -o out/turntable.png
  echo "stylrun: out/demo.png, out/turntable_sheet.png (8 frames, the light orbiting)"
fi
