#!/usr/bin/env bash
# Renders the pictures of docs/integration.md: edge-light on the knot by stylrun (Vulkan, lavapipe)
# and by each client, deferred then forward, side by side (oiiotool, from openimageio-tools):
#   docs/images/integration/opengl.png  the OpenGL 3.3 client (examples/opengl, Mesa llvmpipe)
#   docs/images/integration/three.png   three.js in headless Chromium (examples/three, SwiftShader)
#   docs/images/integration/three-error.png  gooch forward: stylrun, three.js, and in white the
#                                       pixels where they differ by more than 2/255
#   docs/images/integration/godot.png   Godot 3 (examples/godot, GLES3 on llvmpipe under xvfb-run):
#                                       its material only, so edge-light with the mesh curvature
#                                       estimator, then toon-jitter; stylrun forward beside each
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/stylc-integration.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
mkdir -p docs/images/integration "$scratch/es"
cells=()
three=()
for mode in deferred forward; do
  "$BUILD/bin/stylc" styles/edge-light.yaml --target glsl330 --mode "$mode" -o "$scratch/$mode.frag"
  "$BUILD/bin/stylc" styles/edge-light.yaml --target essl300 --mode "$mode" -o "$scratch/es/$mode.es.frag"
  "$BUILD/bin/stylrun" styles/edge-light.yaml --mode "$mode" --mesh builtin:knot --camera 200,20 --size 192x192 \
    --export-mesh "$scratch/mesh.gltf" --export-view "$scratch/view.json" -o "$scratch/$mode-stylrun.png"
  LIBGL_ALWAYS_SOFTWARE=1 "$BUILD/bin/stylgl" --manifest "$scratch/$mode.json" --mesh "$scratch/mesh.gltf" \
    --view "$scratch/view.json" --size 192x192 -o "$scratch/$mode-opengl.png"
  node examples/three/render.mjs --manifest "$scratch/es/$mode.json" --mesh "$scratch/mesh.gltf" \
    --view "$scratch/view.json" --size 192x192 -o "$scratch/$mode-three.png"
  cells+=("$scratch/$mode-stylrun.png" "$scratch/$mode-opengl.png")
  three+=("$scratch/$mode-stylrun.png" "$scratch/$mode-three.png")
done
"$BUILD/bin/stylc" styles/gooch.yaml --target essl300 --mode forward -o "$scratch/es/gooch.es.frag"
"$BUILD/bin/stylrun" styles/gooch.yaml --mode forward --mesh builtin:knot --camera 200,20 --size 192x192 \
  --export-mesh "$scratch/mesh.gltf" --export-view "$scratch/view.json" -o "$scratch/gooch-stylrun.png"
node examples/three/render.mjs --manifest "$scratch/es/gooch.json" --mesh "$scratch/mesh.gltf" \
  --view "$scratch/view.json" --size 192x192 -o "$scratch/gooch-three.png"
oiiotool "$scratch/gooch-stylrun.png" --ch R,G,B "$scratch/gooch-three.png" --ch R,G,B --absdiff \
  --subc 0.0098 --mulc 1000 --clamp:min=0:max=1 -o "$scratch/gooch-error.png"
oiiotool "$scratch/gooch-stylrun.png" --ch R,G,B "$scratch/gooch-three.png" --ch R,G,B "$scratch/gooch-error.png" \
  --mosaic 3x1 -o docs/images/integration/three-error.png
godot=()
for style in edge-light toon-jitter; do
  quality=()
  [ "$style" = edge-light ] && quality=(--quality curvature_estimator=mesh)
  "$BUILD/bin/stylc" "styles/$style.yaml" --target godot "${quality[@]}" -o "$scratch/$style.shader"
  "$BUILD/bin/stylrun" "styles/$style.yaml" --mode forward "${quality[@]}" --mesh builtin:knot --camera 200,20 \
    --size 192x192 --export-mesh "$scratch/mesh.gltf" --export-view "$scratch/view.json" -o "$scratch/$style-stylrun.png"
  examples/godot/run.sh render.gd --manifest "$scratch/$style.json" --mesh "$scratch/mesh.gltf" \
    --view "$scratch/view.json" --size 192x192 -o "$scratch/$style-godot.png" 2>/dev/null
  godot+=("$scratch/$style-stylrun.png" "$scratch/$style-godot.png")
done
oiiotool "${cells[@]}" --mosaic 4x1 --ch R,G,B -o docs/images/integration/opengl.png
oiiotool "${three[@]}" --mosaic 4x1 --ch R,G,B -o docs/images/integration/three.png
oiiotool "${godot[@]}" --mosaic 4x1 --ch R,G,B -o docs/images/integration/godot.png
echo docs/images/integration/{opengl,three,three-error,godot}.png
