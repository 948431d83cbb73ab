#!/usr/bin/env bash
# Renders every example style for the README (docs/images/, small PNGs) with the project's own
# stylrun, then one overview mosaic (oiiotool, from openimageio-tools).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
mkdir -p docs/images
images=()
# The example styles, and the format contract's own complete example last.
for style in styles/*.yaml tests/golden/good/spec_example.yaml; do
  name=$(basename "$style" .yaml)
  "$BUILD/bin/stylrun" "$style" --mesh builtin:knot --size 160x160 --camera 30,25 --background '#26262e' \
    -o "docs/images/$name.png"
  images+=("docs/images/$name.png")
done
# Two rows, as many columns as they take. Opaque RGB: an empty cell of the grid is then dark, not
# transparent.
oiiotool "${images[@]}" --mosaic $(( (${#images[@]} + 1) / 2 ))x2 --ch R,G,B -o docs/images/styles.png
rm -f "${images[@]}"
echo "docs/images/styles.png"
# The distance parametrizations (RR-9225 sec. 10.1) on a shared mesh: ink outlines of constant
# width, a glow beyond the silhouette, Hogarth's sculptural light.
mesh=../shared/meshes/suzanne.gltf
[ -f "$mesh" ] || mesh=builtin:knot
distances=()
for name in ink-outline glow sculptural-light; do
  "$BUILD/bin/stylrun" "styles/$name.yaml" --mesh "$mesh" --size 320x320 --camera 30,15 --background '#26262e' \
    -o "docs/images/distance-$name.png"
  distances+=("docs/images/distance-$name.png")
done
oiiotool "${distances[@]}" --mosaic 3x1 --ch R,G,B -o docs/images/distances.png
rm -f "${distances[@]}"
echo "docs/images/distances.png"
# Cast shadows (shadow(L)): the paper's toon without and with them, the light from the right.
shadows=()
for name in toon toon-shadow; do
  "$BUILD/bin/stylrun" "styles/$name.yaml" --mesh "$mesh" --size 320x320 --camera 30,15 --light key=100,20 \
    --background '#26262e' -o "docs/images/shadow-$name.png"
  shadows+=("docs/images/shadow-$name.png")
done
oiiotool "${shadows[@]}" --mosaic 2x1 --ch R,G,B -o docs/images/shadows.png
rm -f "${shadows[@]}"
echo "docs/images/shadows.png"
# A scene (docs/scenes.md): a toon Suzanne, a steel box and a clay floor, one key light, shadows
# cast between the objects. Suzanne comes from the shared meshes.
if [ -f ../shared/meshes/suzanne.gltf ]; then
  "$BUILD/bin/stylrun" --scene examples/scenes/three-objects.yaml --size 480x320 --camera 20,25,7.5 --background '#26262e' \
    -o docs/images/scenes.png
  echo "docs/images/scenes.png"
fi
