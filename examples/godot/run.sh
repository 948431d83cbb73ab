#!/usr/bin/env bash
# Runs one of this project's scripts (render.gd, check.gd) in Godot 3 (Debian godot3) without a
# display of its own: Godot 3 has no headless
# renderer, so it draws with GLES3 on Mesa's llvmpipe inside a virtual X server (xvfb-run). Its
# user data and settings go to a temporary HOME, removed afterwards; a Godot that hangs (a script
# error leaves it running) is stopped after 120 s. Godot reports a shader it cannot compile only on
# standard error (and draws the object grey): that is an error here, exit status 1.
#
#   examples/godot/run.sh render.gd --manifest STYLE.json --mesh MESH.gltf --view VIEW.json --size WxH -o OUT.png
#   examples/godot/run.sh check.gd SHADER...
set -euo pipefail
script="${1:?usage: run.sh render.gd|check.gd ARGS...}"
shift
here="$(cd "$(dirname "$0")" && pwd)"
home="$(mktemp -d)"
trap 'rm -rf "$home"' EXIT
mkdir -p "$home/.local/share" "$home/.config" "$home/.cache"
status=0
# xvfb-run -a takes the first free display from -n on; two runs started at once from the same
# number can race for it, so each starts from its own random one.
display=$((100 + RANDOM % 5000))
# Godot runs in the project's folder; the scripts resolve relative paths against the caller's.
STYLC_CALLER_DIR="$PWD" HOME="$home" LIBGL_ALWAYS_SOFTWARE=1 timeout 120 xvfb-run -a -n "$display" godot3 --path "$here" --audio-driver Dummy \
  --video-driver GLES3 -s "$script" -- "$@" 2> "$home/stderr" || status=$?
grep -v -e "Invalid locale 'C'" -e "Unsupported locale 'C'" -e "translation.cpp" "$home/stderr" >&2 || true
if grep -q "SHADER ERROR" "$home/stderr"; then
  echo "run.sh: error: Godot could not compile the shader (above)" >&2
  exit 1
fi
exit "$status"
