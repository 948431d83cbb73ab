#!/usr/bin/env bash
# The CMake package as a consumer uses it: install this build into a temporary prefix, build
# examples/cmake against it with GENERATOR, and check the build-step contract:
#   1. a clean build compiles every style once per target (and the embedding example);
#   2. a second build does nothing;
#   3. touching an image one style reads rebuilds that style alone;
#   4. a broken style fails the build with stylc's located diagnostic;
#   5. an asset-only project (project(NAME NONE)) finds the package and uses stylc_add_style.
# usage: consumer_test.sh BUILD_DIR SOURCE_DIR "Ninja"|"Unix Makefiles"
set -euo pipefail
BUILD=$1
SRC=$2
GEN=$3
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$BUILD" --prefix "$T/prefix" > /dev/null
# A copy, so the steps below can touch and break files without changing the repository.
cp -r "$SRC/examples" "$T/examples"
P="$T/examples/cmake"
cmake -S "$P" -B "$T/b" -G "$GEN" -DCMAKE_PREFIX_PATH="$T/prefix" -DCMAKE_BUILD_TYPE=Release > "$T/configure.log" 2>&1 ||
  { cat "$T/configure.log"; fail "configure"; }

build() { cmake --build "$T/b" > "$T/$1.log" 2>&1; }
# The custom commands' COMMENT lines: "stylc styles/NAME.yaml (TARGET)".
compiled() { grep -o 'stylc styles/[a-z]*\.yaml ([a-z]*)' "$T/$1.log" | sort || true; }

build clean || { cat "$T/clean.log"; fail "clean build"; }
expected=$(printf 'stylc styles/%s.yaml (%s)\n' rim glsl rim spirv skin glsl skin spirv toon glsl toon spirv | sort)
[ "$(compiled clean)" = "$expected" ] || { cat "$T/clean.log"; fail "clean build compiled: $(compiled clean)"; }
for t in glsl spirv; do
  ext=$([ $t = glsl ] && echo .glsl || echo .spv)
  for s in toon rim skin; do
    [ -s "$T/b/game_styles/$t/$s$ext" ] && [ -s "$T/b/game_styles/$t/$s.json" ] || fail "missing $t/$s$ext"
  done
  [ -s "$T/b/game_styles/$t/skin.atlas.png" ] || fail "missing $t/skin.atlas.png"
done
"$T/b/hot_reload" "$P/styles/toon.yaml" > "$T/embed.log" || { cat "$T/embed.log"; fail "hot_reload"; }
grep -q "compiled 'toon': 1 pass(es)" "$T/embed.log" || { cat "$T/embed.log"; fail "hot_reload output"; }

# 2. Nothing to do.
if [ "$GEN" = Ninja ]; then
  ninja -C "$T/b" -n > "$T/dry.log"
  grep -q 'no work to do' "$T/dry.log" || { cat "$T/dry.log"; fail "ninja -n has work after a build"; }
else
  # CMake's Makefiles re-enter their sub-makes on every run, so `make -q` on the top level is
  # always "out of date"; ask the style target's own makefile about its outputs instead.
  # build.make names the outputs relative to the build folder.
  outputs=$(cd "$T/b" && ls game_styles/*/*.json game_styles/glsl/*.glsl game_styles/spirv/*.spv)
  grep -q 'game_styles/glsl/skin.glsl:' "$T/b/CMakeFiles/game_styles.dir/build.make" || fail "build.make has no rule for the outputs"
  (cd "$T/b" && make -q -f CMakeFiles/game_styles.dir/build.make $outputs) || fail "make -q: outputs out of date"
fi
build again || { cat "$T/again.log"; fail "second build"; }
[ -z "$(compiled again)" ] || fail "second build compiled: $(compiled again)"

# 3. The image skin.yaml reads: skin alone, for each target.
sleep 1
touch "$P/ramps/skin.png"
if [ "$GEN" = Ninja ]; then
  ninja -C "$T/b" -n > "$T/dry2.log"
  grep -q 'stylc styles/skin.yaml' "$T/dry2.log" || fail "ninja -n does not see the touched image"
else
  # The same question as above, now expected to say "out of date": the check can fail.
  if (cd "$T/b" && make -q -f CMakeFiles/game_styles.dir/build.make $outputs); then
    fail "make -q does not see the touched image"
  fi
fi
build image || { cat "$T/image.log"; fail "build after touching the image"; }
[ "$(compiled image)" = "$(printf 'stylc styles/skin.yaml (glsl)\nstylc styles/skin.yaml (spirv)')" ] ||
  fail "touching skin.png compiled: $(compiled image)"

# 4. A broken style: the build fails and shows where.
printf 'stylc: 1\nlayers:\n  - behavior: frobnicate\n' > "$P/styles/rim.yaml"
if build broken; then fail "a broken style built"; fi
grep -q 'rim.yaml:3:15: error: unknown name .frobnicate.' "$T/broken.log" || { cat "$T/broken.log"; fail "no located diagnostic"; }
# 5. An asset-only project, project(NAME NONE): no compiler, so the library's dependencies cannot
#    be found (FindThreads needs C or CXX); find_package(stylc) and stylc_add_style work all the
#    same, and asking for the library is an error saying why.
A="$T/assets"
mkdir -p "$A/styles"
cp "$SRC/styles/toon.yaml" "$A/styles/"
cat > "$A/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(assets NONE)
find_package(stylc 0.1 REQUIRED)
stylc_add_style(assets STYLES styles/toon.yaml)
CMAKE
cmake -S "$A" -B "$T/ab" -G "$GEN" -DCMAKE_PREFIX_PATH="$T/prefix" > "$T/assets.log" 2>&1 ||
  { cat "$T/assets.log"; fail "configure an asset-only project"; }
cmake --build "$T/ab" >> "$T/assets.log" 2>&1 || { cat "$T/assets.log"; fail "build an asset-only project"; }
[ -s "$T/ab/assets/toon.glsl" ] && [ -s "$T/ab/assets/toon.json" ] || fail "asset-only project: no toon.glsl"
sed -i 's/REQUIRED)/REQUIRED COMPONENTS compiler)/' "$A/CMakeLists.txt"
if cmake -S "$A" -B "$T/ab2" -G "$GEN" -DCMAKE_PREFIX_PATH="$T/prefix" > "$T/assets2.log" 2>&1; then
  fail "an asset-only project found stylc's compiler component"
fi
grep -q "needs C or CXX enabled" "$T/assets2.log" || { cat "$T/assets2.log"; fail "no reason for the missing component"; }
echo "consumer project OK with $GEN"
