#!/usr/bin/env bash
# Installs the Debian 12 packages stylc needs; does nothing when all are present.
# Idempotent: safe to run before every build (make demo / make test call it).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  glslang-dev glslang-tools spirv-tools
  libyaml-cpp-dev libglm-dev nlohmann-json3-dev
  libopenimageio-dev openimageio-tools
  libgtest-dev libgmock-dev libbenchmark-dev
  libtinygltf-dev libstb-dev libpng-dev ninja-build libspirv-cross-c-shared-dev
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  libcli11-dev
  # stylrun --serve's HTTP server (runtime/serve), and zlib for its frames.
  libcpp-httplib-dev zlib1g-dev
  # stylfit's least-squares solves (fit/), the surface smoothing's sparse solve (runtime/src).
  libeigen3-dev
  # The simplified bunny of the surface smoothing's tessellation test (runtime/tests).
  libmeshoptimizer-dev
  # shadow(L)'s independent reference: rays against the mesh's triangles (tests/independent).
  libembree-dev
  # Command-line parsing (CLI11): stylrun, stylfit, the bench programs.
  libcli11-dev
  python3 python3-jsonschema python3-yaml
  # The OpenGL 3.3 client (examples/opengl): EGL without a window on Mesa's llvmpipe, libepoxy.
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  # The three.js client (examples/three): headless Chromium with SwiftShader's WebGL2. Node and
  # npm are the machine's (Debian's npm package conflicts with them).
  chromium
  # The Godot 3 client (examples/godot): Godot 3.2.3 has no headless renderer, so it draws with
  # GLES3 on llvmpipe inside a virtual X server.
  godot3 xvfb xauth
  # The Blender add-on (blender/stylc_render): Blender 3.4 draws styles headlessly on EGL, llvmpipe;
  # pypng reads the atlas (Blender refuses to load images while its viewport draws).
  blender python3-png
  # libFuzzer and its sanitizer runtimes (scripts/fuzz.sh, make fuzz): clang 14 of Debian 12.
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

# The three.js client's npm packages, from its committed lockfile, when they are not there yet
# or the lockfile changed since.
npm_packages() {
  local dir=examples/three
  [ -f "$dir/package-lock.json" ] || return 0
  if [ ! -f "$dir/node_modules/.package-lock.json" ] || [ "$dir/package-lock.json" -nt "$dir/node_modules/.package-lock.json" ]; then
    command -v npm >/dev/null || { echo "install-deps: npm is needed for examples/three (Node 20 and npm come with the machine)" >&2; exit 1; }
    echo "install-deps: npm ci in $dir"
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  fi
}
cd "$(dirname "$0")/.."

if [ ${#missing[@]} -eq 0 ]; then
  npm_packages
  exit 0
fi

echo "install-deps: installing ${#missing[@]} Debian packages (a few minutes on a fresh machine): ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: apt-get update"
$SUDO apt-get update -qq
echo "install-deps: apt-get install"
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
npm_packages
echo "install-deps: done"
