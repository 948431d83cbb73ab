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
  python3 python3-jsonschema python3-yaml
  # The OpenGL 3.3 client (examples/opengl): EGL without a window on Mesa's llvmpipe, libepoxy.
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  # libFuzzer and its sanitizer runtimes (scripts/fuzz.sh, make fuzz): clang 14 of Debian 12.
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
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
echo "install-deps: done"
