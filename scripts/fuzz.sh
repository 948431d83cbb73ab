#!/usr/bin/env bash
# libFuzzer on the whole compiler (tests/fuzz/fuzz_compile.cpp) under ASan and UBSan, for
# FUZZ_SECONDS (default 1800). Builds build-fuzz/ with clang, seeds a working corpus outside the
# repository (build-fuzz/corpus, kept across runs) from the example styles, the golden inputs and
# tests/fuzz/regressions, runs, then prints a summary and writes it into docs/fuzzing.md (between
# the fuzz-run markers). libFuzzer stops at the first input that breaks stylc (saved in
# build-fuzz/artifacts/); the script then starts it again on the grown corpus until the time is
# up, so one run reports every bug it meets. Afterwards every saved input is run again on its own,
# and its time and outcome are reported (a "timeout" on a loaded machine may be CPU starvation).
#
#   FUZZ_SECONDS=60 bash scripts/fuzz.sh     # a short smoke run
#   FUZZ_NO_DOC=1 ...                        # do not touch docs/fuzzing.md
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
FUZZ_SECONDS=${FUZZ_SECONDS:-1800}
BUILD=${FUZZ_BUILD:-$ROOT/build-fuzz}
JOBS=${JOBS:-$(nproc)}
NICE=${FUZZ_NICE:-5}
# A unit slower than SLOW_SECONDS is reported as slow (and saved as slow-unit-*); libFuzzer's own
# timeout (wall clock) is larger so that a loaded machine does not turn waiting into "timeouts".
SLOW_SECONDS=${FUZZ_SLOW_SECONDS:-2}
TIMEOUT_SECONDS=${FUZZ_TIMEOUT_SECONDS:-30}
RSS_MB=${FUZZ_RSS_MB:-4096}

bash scripts/install-deps.sh
export CCACHE_BASEDIR=$ROOT CCACHE_DIR=${CCACHE_DIR:-$HOME/.ccache}
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  "${launcher[@]}" -DSTYLC_FUZZ=ON -DSTYLC_SANITIZE=ON -DSTYLC_WITH_RUNTIME=OFF -DSTYLC_WITH_BENCH=OFF >/dev/null
cmake --build "$BUILD" -j "$JOBS" --target stylc_fuzz_compile >/dev/null
fuzzer=$BUILD/bin/stylc_fuzz_compile

# Seeds are copied: libFuzzer writes new units into the first corpus folder only, but keeping the
# repository's files out of its reach costs nothing.
seeds=$BUILD/seeds corpus=$BUILD/corpus artifacts=$BUILD/artifacts logs=$BUILD/logs
rm -rf "$seeds" "$artifacts" "$logs"
mkdir -p "$seeds" "$corpus" "$artifacts" "$logs"
for f in styles/*.yaml tests/golden/good/*.yaml tests/golden/bad/*.yaml tests/fuzz/regressions/*; do
  [ -f "$f" ] || continue
  case "$f" in *.md) continue ;; esac
  cp "$f" "$seeds/$(echo "$f" | tr / _)"
done
corpus_before=$(find "$corpus" -type f | wc -l)

# No leak or report is suppressed: the Debian libraries the compiler links have been clean so far.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The working directory is the repository root: fuzz inputs are compiled as
# tests/golden/good/fuzz.yaml, so the seeds' relative images resolve.
start=$(date +%s)
segment=0
while :; do
  left=$((start + FUZZ_SECONDS - $(date +%s)))
  [ "$left" -gt 0 ] || break
  segment=$((segment + 1))
  set +e
  nice -n "$NICE" "$fuzzer" -max_total_time="$left" -timeout="$TIMEOUT_SECONDS" \
    -report_slow_units="$SLOW_SECONDS" -rss_limit_mb="$RSS_MB" -max_len=8192 -dict=tests/fuzz/style.dict \
    -artifact_prefix="$artifacts/" -print_final_stats=1 "$corpus" "$seeds" >"$logs/run$segment.log" 2>&1
  status=$?
  set -e
  echo "fuzz: segment $segment ended with status $status"
  [ "$status" -ne 0 ] || break
  [ "$segment" -lt 50 ] || break  # the same bug again and again: stop, the report shows it
done
end=$(date +%s)
elapsed=$((end - start))

# Totals over the segments, from libFuzzer's final statistics; coverage from the last status line.
sum_stat() { cat "$logs"/run*.log | sed -nE "s/^stat::$1: *([0-9]+)/\1/p" | awk '{ s += $1 } END { print s + 0 }'; }
execs=$(sum_stat number_of_executed_units)
new_units=$(sum_stat new_units_added)
peak_rss=$(cat "$logs"/run*.log | sed -nE 's/^stat::peak_rss_mb: *([0-9]+)/\1/p' | sort -n | tail -n 1)
last=$(cat "$logs"/run*.log | grep -E '^#[0-9]+.*cov: ' | tail -n 1 || true)
cov=$(echo "$last" | sed -nE 's/.* cov: ([0-9]+).*/\1/p')
ft=$(echo "$last" | sed -nE 's/.* ft: ([0-9]+).*/\1/p')
exec_per_s=$(awk -v e="$execs" -v t="$elapsed" 'BEGIN { printf "%.1f", (t > 0 ? e / t : 0) }')
count() { find "$artifacts" -maxdepth 1 -name "$1-*" | wc -l; }
crashes=$(count crash) leaks=$(count leak) timeouts=$(count timeout) ooms=$(count oom) slow=$(count slow-unit)
corpus_files=$(find "$corpus" -type f | wc -l)
corpus_kb=$(du -sk "$corpus" | cut -f1)
slowest=$(cat "$logs"/run*.log | sed -nE 's/^stat::slowest_unit_time_sec: *([0-9]+)/\1/p' | sort -n | tail -n 1)

# Each saved input alone, on the same build: does it still fail, and how long does it take?
triage=""
for a in "$artifacts"/*; do
  [ -f "$a" ] || continue
  set +e
  out=$(cd "$ROOT" && "$fuzzer" -runs=1 -timeout="$TIMEOUT_SECONDS" -rss_limit_mb="$RSS_MB" "$a" 2>&1)
  st=$?
  set -e
  ms=$(echo "$out" | sed -nE 's/^Executed .* in ([0-9]+) ms$/\1/p')
  triage+="| \`$(basename "$a")\` | $([ "$st" -eq 0 ] && echo "passes alone" || echo "fails alone (status $st)") | ${ms:-?} ms |"$'\n'
done

summary=$(cat <<SUMMARY
| | |
|---|---|
| Date | $(date -u +'%Y-%m-%d %H:%M UTC') |
| Machine | $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), shared; load average $(cut -d' ' -f1-3 /proc/loadavg) at the end), $(clang++ --version | head -n 1) |
| Command | \`FUZZ_SECONDS=$FUZZ_SECONDS make fuzz\` (\`nice -n $NICE\`, one process, -timeout=$TIMEOUT_SECONDS) |
| Run length | ${elapsed} s in $segment libFuzzer run(s) |
| Executions | $execs |
| Executions per second | $exec_per_s |
| Coverage (libFuzzer cov / ft, last status line) | ${cov:-?} / ${ft:-?} |
| Corpus | $corpus_before files before, $corpus_files after ($corpus_kb KiB, build-fuzz/corpus); $new_units new units this run |
| Crashes (incl. ASan/UBSan reports) | $crashes |
| Leaks | $leaks |
| Timeouts (> ${TIMEOUT_SECONDS} s wall) | $timeouts |
| Out of memory (> ${RSS_MB} MiB) | $ooms; peak RSS ${peak_rss:-?} MiB |
| Units slower than ${SLOW_SECONDS} s (wall) | $slow; slowest ${slowest:-?} s |
SUMMARY
)
if [ -n "$triage" ]; then
  summary+=$'\n\n'"Saved inputs, each run again alone afterwards:"$'\n\n'"| input | result | time |"$'\n'"|---|---|---|"$'\n'"${triage%$'\n'}"
fi
echo "$summary"
echo "logs: $logs/; inputs that broke stylc: $artifacts/"

if [ -z "${FUZZ_NO_DOC:-}" ] && [ -f docs/fuzzing.md ]; then
  python3 scripts/replace-doc-section.py docs/fuzzing.md "<!-- fuzz-run:begin (scripts/fuzz.sh writes this) -->" "<!-- fuzz-run:end -->" "$summary"
  echo "docs/fuzzing.md updated"
fi
[ $((crashes + leaks + timeouts + ooms)) -eq 0 ]
