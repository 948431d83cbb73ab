#!/usr/bin/env bash
# Renders the pictures of docs/blender.md with the add-on in Blender (EGL, llvmpipe), over grey:
#   docs/images/blender/scene.png  three objects, each its own style (toon, woven, glow), one F12
#   docs/images/blender/glow.png   glow on suzanne: stylrun (Vulkan, lavapipe), then Blender
#   docs/images/blender/ui.png     the window (xvfb-run): the viewport in Rendered mode and the
#                                  material's panel with a broken style's located diagnostic
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/stylc-blender-images.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
mkdir -p docs/images/blender
"$BUILD/bin/stylrun" styles/glow.yaml --mesh ../shared/meshes/suzanne.gltf --size 192x192 \
  --export-mesh "$scratch/mesh.gltf" --export-view "$scratch/view.json" -o "$scratch/glow-stylrun.png"
args=(-- "$PWD" "$BUILD/bin/stylc" "$scratch/mesh.gltf" "$scratch/view.json" "$scratch")
HOME="$scratch" TMPDIR="$scratch" blender -b --factory-startup --python-exit-code 1 \
  --python scripts/render-blender-images.py "${args[@]}"
# A .blend on the command line keeps the splash screen off the window.
HOME="$scratch" blender -b --factory-startup --python-expr \
  "import bpy; bpy.ops.wm.save_as_mainfile(filepath='$scratch/empty.blend')" >/dev/null
HOME="$scratch" TMPDIR="$scratch" xvfb-run -a -s "-screen 0 1280x720x24" blender --factory-startup \
  "$scratch/empty.blend" --python scripts/render-blender-ui.py "${args[@]}"
grey() {  # IMAGE OUT: the image over #404040, opaque
  oiiotool "$1" --pattern constant:color=0.25,0.25,0.25,1 "$(oiiotool --info "$1" | sed -E 's/.*: *([0-9]+) x *([0-9]+),.*/\1x\2/')" 4 \
    --over --ch R,G,B -o "$2"
}
grey "$scratch/scene.png" docs/images/blender/scene.png
oiiotool "$scratch/glow-stylrun.png" "$scratch/glow-blender.png" --mosaic 2x1 -o "$scratch/glow.png"
grey "$scratch/glow.png" docs/images/blender/glow.png
oiiotool "$scratch/ui.png" --resize 960x540 --ch R,G,B -o docs/images/blender/ui.png
