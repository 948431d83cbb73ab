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
  "$BUILD/bin/stylrun" styles/edge-light.yaml --mesh builtin:knot --size 512x512 -o out/demo.png
  echo "stylrun: out/demo.png"
fi
