#!/usr/bin/env bash
# Renders the pictures of docs/forward.md and docs/style-format.md with the project's own stylrun
# (oiiotool, from openimageio-tools, makes the mosaics):
#   docs/images/transfer/noise.png   toon-jitter on four meshes of very different sizes: object
#                                    space (the default) above, the same style in model space below
#   docs/images/transfer/lic.png     woven (LIC), likewise
#   docs/images/curvature/estimators.png
#                                    a grey curvature style on four meshes: the stencil,
#                                    the derivative approximation and the mesh's own curvature
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
MESHES=${MESHES:-../shared/meshes}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/stylc-transfer.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
mkdir -p docs/images/transfer docs/images/curvature
run() { "$BUILD/bin/stylrun" "$@" --size 192x192 --background '#26262e' >/dev/null; }
meshes=("$MESHES/stanford-bunny.gltf" "$MESHES/spot.gltf" builtin:knot "$MESHES/teapot.gltf")

for style in toon-jitter woven; do
  # The same style with every noise in raw model units.
  sed 's/seed: \([0-9]*\)/seed: \1, space: model/' "styles/$style.yaml" >"$scratch/$style-model.yaml"
  cells=()
  for variant in "styles/$style.yaml" "$scratch/$style-model.yaml"; do
    for i in "${!meshes[@]}"; do
      out="$scratch/$style-$(basename "$variant" .yaml)-$i.png"
      run "$variant" --mesh "${meshes[$i]}" --normals smooth --camera 30,20 -o "$out"
      cells+=("$out")
    done
  done
  kind=$([[ $style == woven ]] && echo lic || echo noise)
  oiiotool "${cells[@]}" --mosaic 4x2 --ch R,G,B -o "docs/images/transfer/$kind.png"
  echo "docs/images/transfer/$kind.png"
done

cat >"$scratch/curvature.yaml" <<'YAML'
stylc: 1
name: curvature
params: { curvature_scale: 0.1 }
layers:
  - behavior: curvature
YAML
cells=()
for mesh in "$MESHES/spot.gltf" "$MESHES/stanford-bunny.gltf" builtin:knot builtin:torus; do
  for estimator in stencil derivatives mesh; do
    out="$scratch/curvature-$(basename "$mesh" .gltf | tr ':' '-')-$estimator.png"
    run "$scratch/curvature.yaml" --mesh "$mesh" --normals smooth --camera 210,15 --quality "curvature_estimator=$estimator" -o "$out"
    cells+=("$out")
  done
done
oiiotool "${cells[@]}" --mosaic 3x4 --ch R,G,B -o docs/images/curvature/estimators.png
echo "docs/images/curvature/estimators.png"
