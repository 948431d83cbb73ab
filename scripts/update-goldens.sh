#!/usr/bin/env bash
# Rewrites every golden file (IR, GLSL, diagnostics) from the current compiler. Read the diff
# before committing: a golden is a claim that the output is right. Goldens still compile and
# validate when the test runs, so a broken shader cannot be blessed this way.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
cmake --build "$BUILD" --target stylc_golden_tests -j "$(nproc)" >/dev/null
"$BUILD/bin/stylc_golden_tests" --update >/dev/null
if [ -x "$BUILD/bin/stylc_style_tests" ]; then
  cmake --build "$BUILD" --target stylc_style_tests -j "$(nproc)" >/dev/null
  STYLC_UPDATE_GOLDENS=1 "$BUILD/bin/stylc_style_tests" --gtest_filter='*GoldenImages*' >/dev/null
fi
git status --short tests/golden
