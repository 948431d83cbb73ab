#!/bin/sh
# Runs viewport.py in Blender with a window under xvfb-run: BLENDER XVFB_RUN SCRATCH ARGS...
# (viewport.py's arguments; its output folder is SCRATCH/out). An empty .blend opened on the
# command line keeps the splash screen off the viewport.
set -eu
blender=$1 xvfb=$2 scratch=$3
shift 3
mkdir -p "$scratch"
export HOME="$scratch" TMPDIR="$scratch"
"$blender" -b --factory-startup --python-expr \
  "import bpy; bpy.ops.wm.save_as_mainfile(filepath='$scratch/empty.blend')" >/dev/null
exec "$xvfb" -a -s "-screen 0 800x600x24" "$blender" --factory-startup "$scratch/empty.blend" \
  --python "$(dirname "$0")/viewport.py" -- "$@" "$scratch/out"
