#!/usr/bin/env bash
# Renders the pictures of docs/blender.md with the add-on in headless Blender (EGL, llvmpipe):
#   docs/images/blender/scene.png  three objects, each its own style (toon, woven, glow), one F12
#   docs/images/blender/glow.png   glow on suzanne: stylrun (Vulkan, lavapipe), then Blender
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/stylc-blender-images.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
mkdir -p docs/images/blender
"$BUILD/bin/stylrun" styles/glow.yaml --mesh ../shared/meshes/suzanne.gltf --size 192x192 \
  --export-mesh "$scratch/mesh.gltf" --export-view "$scratch/view.json" -o "$scratch/glow-stylrun.png"
HOME="$scratch" TMPDIR="$scratch" blender -b --factory-startup --python-exit-code 1 \
  --python scripts/render-blender-images.py -- "$PWD" "$BUILD/bin/stylc" "$scratch/mesh.gltf" "$scratch/view.json" "$scratch"
oiiotool "$scratch/scene.png" --ch R,G,B,A=1.0 -o docs/images/blender/scene.png
oiiotool "$scratch/glow-stylrun.png" "$scratch/glow-blender.png" --mosaic 2x1 --ch R,G,B,A=1.0 -o docs/images/blender/glow.png
