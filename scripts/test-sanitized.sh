#!/usr/bin/env bash
# The whole test suite (compiler, CPU reference, runtime on lavapipe) built with AddressSanitizer
# and UndefinedBehaviorSanitizer (-DSTYLC_SANITIZE=ON, gcc) in build-sanitized/ and run by ctest.
# Any ASan or UBSan report fails its test (UBSan does not recover; ASan aborts). Leaks whose stack
# passes through Mesa/lavapipe, LLVM or the Vulkan loader and layers are suppressed by
# tests/fuzz/lsan.supp, which names driver libraries only, never stylc code.
#
#   SANITIZED_TESTS=REGEX bash scripts/test-sanitized.sh   # only the tests ctest -R REGEX selects
#   SANITIZED_EXCLUDE=REGEX ...                            # ctest -E REGEX
#   SANITIZED_DOC=1 ...                                    # write the result into docs/fuzzing.md
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
BUILD=${SANITIZED_BUILD:-$ROOT/build-sanitized}
JOBS=${JOBS:-$(nproc)}

bash scripts/install-deps.sh
export CCACHE_BASEDIR=$ROOT CCACHE_DIR=${CCACHE_DIR:-$HOME/.ccache}
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# Set before building too: gtest_discover_tests runs the test executables at build time.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:check_initialization_order=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$ROOT/tests/fuzz/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

cpu() { awk '{ print $14 + $15 + $16 + $17 }' /proc/$$/stat; }  # own and children's CPU ticks
ticks=$(getconf CLK_TCK)
start=$(date +%s) cpu0=$(cpu)
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" -DSTYLC_SANITIZE=ON \
  -DSTYLC_WITH_RUNTIME=ON -DSTYLC_WITH_BENCH=OFF >/dev/null
# gtest_discover_tests lists each test executable at build time with a 5 s limit; an ASan build
# that links OpenImageIO can miss it on a loaded machine, mostly in the leak check at exit, which
# a listing does not need. A failed build is tried once more (the listing then runs again).
build() { ASAN_OPTIONS=detect_leaks=0 cmake --build "$BUILD" -j "$JOBS" -- -k >>"$BUILD/build.log" 2>&1; }
: >"$BUILD/build.log"
if ! build && ! build; then
  grep -E -B2 -A12 'error|Error running' "$BUILD/build.log" | tail -n 60
  exit 1
fi
built=$(date +%s) cpu1=$(cpu)
# Keep every library mapped until exit (tests/fuzz/keep_loaded.c): otherwise the loader has
# unloaded lavapipe when LSan runs, its leaks show as "<unknown module>" and the suppressions
# cannot tell them from stylc's. The preload comes before libasan, hence verify_asan_link_order=0.
cc -shared -fPIC -O2 tests/fuzz/keep_loaded.c -o "$BUILD/libkeep_loaded.so"
export LD_PRELOAD=$BUILD/libkeep_loaded.so${LD_PRELOAD:+:$LD_PRELOAD}
export ASAN_OPTIONS=$ASAN_OPTIONS:verify_asan_link_order=0
args=(--output-on-failure -j "$JOBS" --timeout 900)
[ -n "${SANITIZED_TESTS:-}" ] && args+=(-R "$SANITIZED_TESTS")
[ -n "${SANITIZED_EXCLUDE:-}" ] && args+=(-E "$SANITIZED_EXCLUDE")
set +e
(cd "$BUILD" && ctest "${args[@]}") 2>&1 | tee "$BUILD/ctest.log"
rc=${PIPESTATUS[0]}
set -e
end=$(date +%s) cpu2=$(cpu)
result=$(grep -E '^[0-9]+% tests passed' "$BUILD/ctest.log" | tail -n 1)
failed=$(sed -n '/The following tests FAILED/,$p' "$BUILD/ctest.log" | grep -E '^\s+[0-9]+ - ' | sed 's/^ *//' || true)
summary=$(cat <<SUMMARY
| | |
|---|---|
| Date | $(date -u +'%Y-%m-%d %H:%M UTC') |
| Machine | $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), shared; load average $(cut -d' ' -f1-3 /proc/loadavg) at the end), $(c++ --version | head -n 1), Mesa $(dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null) |
| Command | \`make test-sanitized\`${SANITIZED_TESTS:+ (-R $SANITIZED_TESTS)}${SANITIZED_EXCLUDE:+ (-E $SANITIZED_EXCLUDE)} |
| Build | $((built - start)) s wall, $(((cpu1 - cpu0) / ticks)) s CPU (ccache as it was) |
| Tests | $((end - built)) s wall, $(((cpu2 - cpu1) / ticks)) s CPU |
| Result | ${result:-no ctest summary} |
| Failed | ${failed:-none} |
SUMMARY
)
echo "$summary"
if [ -n "${SANITIZED_DOC:-}" ] && [ -f docs/fuzzing.md ]; then
  python3 scripts/replace-doc-section.py docs/fuzzing.md "<!-- sanitized:begin (scripts/test-sanitized.sh writes this) -->" "<!-- sanitized:end -->" "$summary"
  echo "docs/fuzzing.md updated"
fi
exit "$rc"
