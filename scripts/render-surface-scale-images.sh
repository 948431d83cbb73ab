#!/usr/bin/env bash
# Renders the pictures of docs/style-format.md's "Surface scale" with the project's own stylrun
# (oiiotool, from openimageio-tools, makes the mosaics):
#   docs/images/surface-scale/toon.png       styles/toon-smooth.yaml on the bunny at surface
#                                            scales 0, 0.02, 0.05 and 0.1
#   docs/images/surface-scale/curvature.png  a grey curvature layer (the mesh estimator) on the
#                                            bunny and spot at 0, 0.02 and 0.05
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
MESHES=${MESHES:-../shared/meshes}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/stylc-surface.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
mkdir -p docs/images/surface-scale
run() { "$BUILD/bin/stylrun" "$@" --background '#26262e' >/dev/null; }

cells=()
for s in 0 0.02 0.05 0.1; do
  run styles/toon-smooth.yaml --mesh "$MESHES/stanford-bunny.obj" --size 320x320 --camera 30,15 \
    --quality "surface_scale=$s" -o "$scratch/toon-$s.png"
  cells+=("$scratch/toon-$s.png")
done
oiiotool "${cells[@]}" --mosaic 4x1 --ch R,G,B -o docs/images/surface-scale/toon.png
echo "docs/images/surface-scale/toon.png"

cat >"$scratch/curvature.yaml" <<'YAML'
stylc: 1
name: curvature
params: { curvature_scale: 0.1 }
quality: { curvature_estimator: mesh }
layers:
  - behavior: curvature
YAML
cells=()
for mesh in stanford-bunny spot; do
  for s in 0 0.02 0.05; do
    run "$scratch/curvature.yaml" --mesh "$MESHES/$mesh.obj" --size 256x256 --camera 210,15 \
      --quality "surface_scale=$s" -o "$scratch/curvature-$mesh-$s.png"
    cells+=("$scratch/curvature-$mesh-$s.png")
  done
done
oiiotool "${cells[@]}" --mosaic 3x2 --ch R,G,B -o docs/images/surface-scale/curvature.png
echo "docs/images/surface-scale/curvature.png"
