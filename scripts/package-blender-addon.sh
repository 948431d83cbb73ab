#!/usr/bin/env bash
# Builds the installable Blender add-on: OUT.zip (default build/stylc_render.zip) holding the
# folder stylc_render/, for Edit > Preferences > Add-ons > Install (docs/blender.md).
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-build/stylc_render.zip}")
case "$out" in *.zip) ;; *) echo "package-blender-addon: the output must end in .zip: $out" >&2; exit 2 ;; esac
[ -d "$(dirname "$out")" ] || { echo "package-blender-addon: no folder $(dirname "$out")" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/stylc_render"
cp blender/stylc_render/*.py "$tmp/stylc_render/"
# Written beside the output, then renamed: an existing zip is replaced only by a complete one.
(cd "$tmp" && cmake -E tar cf "$tmp/addon.zip" --format=zip stylc_render)
mv "$tmp/addon.zip" "$out"
echo "package-blender-addon: wrote $out"
