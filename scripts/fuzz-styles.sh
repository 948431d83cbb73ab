#!/usr/bin/env bash
# The long run of the random style generator (tests/stylegen/): STYLES generated styles from
# SEED (default 5000 from 100000) and PAIRS metamorphic pairs (default 500), each compiled,
# rendered on lavapipe with the validation layer and checked against the CPU reference. Prints
# styles tried and failures (with seeds), and writes the run's figures into
# docs/generated-styles.md. Runs niced: it is meant for a machine others are using too.
#
#   bash scripts/fuzz-styles.sh [BUILD]        # BUILD defaults to build/
#   STYLES=200 PAIRS=20 bash scripts/fuzz-styles.sh build-gen
#   MAX_SECONDS=1800 ...                       # stop early; the report counts what ran
#   STYLEGEN_NO_DOC=1 ...                      # do not touch docs/generated-styles.md
#   stylegen_run --print SEED                  # the style of one seed
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
BUILD=${1:-build}
STYLES=${STYLES:-5000}
SEED=${SEED:-100000}
PAIRS=${PAIRS:-500}
MAX_SECONDS=${MAX_SECONDS:-0}   # 0: no limit; else stop after this many seconds and report what ran
NICE=${NICE:-10}
JOBS=${JOBS:-$(nproc)}

cmake --build "$BUILD" -j "$JOBS" --target stylegen_run >/dev/null
runner="$BUILD/bin/stylegen_run"
if [[ ! -x $runner ]]; then
  echo "fuzz-styles: $runner was not built (configure with -DSTYLC_WITH_RUNTIME=ON)" >&2
  exit 1
fi
report=()
# Relative (the script runs from the checkout), so the report's command line names no machine path.
if [[ -z ${STYLEGEN_NO_DOC:-} ]]; then report=(--report docs/generated-styles.md); fi
# The failures' details (seed, YAML, report) go to stderr; keep them beside the build.
log="$BUILD/fuzz-styles.log"
echo "fuzz-styles: $STYLES styles and $PAIRS pairs from seed $SEED; details in $log"
status=0
nice -n "$NICE" "$runner" --styles "$STYLES" --seed "$SEED" --pairs "$PAIRS" --max-seconds "$MAX_SECONDS" \
  "${report[@]}" 2>"$log" || status=$?
grep -c '^FAIL' "$log" >/dev/null && grep '^FAIL' "$log" | head -20 || true
exit $status
