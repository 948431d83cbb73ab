#!/usr/bin/env bash
# libFuzzer under ASan and UBSan on one target of tests/fuzz for FUZZ_SECONDS (default 1800):
#
#   compile     the whole compiler, style text in (tests/fuzz/fuzz_compile.cpp)
#   front_end   the compiler up to the GLSL writers and the manifest, no glslang
#   structured  the front end, with a mutator from the style generator's grammar
#   image       PNG, EXR and TIFF reading (image maps)
#   gltf, obj   stylrun's mesh loaders
#   manifest    stylrun's manifest reading and its checks against the shaders
#
# Builds build-fuzz/ with clang, seeds a working corpus outside the repository
# (build-fuzz/corpus-TARGET, kept across runs), runs, then prints a summary and writes it into
# docs/fuzzing.md (between that target's fuzz-run markers). libFuzzer stops at the first input
# that breaks its target (saved in build-fuzz/artifacts-TARGET/); the script then starts it again
# on the grown corpus until the time is up, so one run reports every bug it meets. Afterwards
# every saved input is run again on its own, and its time and outcome are reported (a "timeout"
# on a loaded machine may be CPU starvation).
#
#   bash scripts/fuzz.sh gltf                     # 30 minutes on the glTF loader
#   FUZZ_SECONDS=60 bash scripts/fuzz.sh compile  # a short smoke run
#   FUZZ_NO_DOC=1 ...                             # do not touch docs/fuzzing.md
#   FUZZ_NO_BUILD=1 ...                           # reuse build-fuzz as it is (runs in parallel)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
TARGET=${1:-compile}
case "$TARGET" in
  compile | front_end | structured | image | gltf | obj | manifest) ;;
  *) echo "fuzz.sh: unknown target '$TARGET' (compile, front_end, structured, image, gltf, obj, manifest)" >&2; exit 2 ;;
esac
FUZZ_SECONDS=${FUZZ_SECONDS:-1800}
BUILD=${FUZZ_BUILD:-$ROOT/build-fuzz}
JOBS=${JOBS:-$(nproc)}
NICE=${FUZZ_NICE:-5}
# A unit slower than SLOW_SECONDS is reported as slow (and saved as slow-unit-*); libFuzzer's own
# timeout (wall clock) is larger so that a loaded machine does not turn waiting into "timeouts".
SLOW_SECONDS=${FUZZ_SLOW_SECONDS:-2}
TIMEOUT_SECONDS=${FUZZ_TIMEOUT_SECONDS:-30}
RSS_MB=${FUZZ_RSS_MB:-4096}
case "$TARGET" in
  gltf) MAX_LEN=${FUZZ_MAX_LEN:-65536} ;;
  image) MAX_LEN=${FUZZ_MAX_LEN:-16384} ;;
  *) MAX_LEN=${FUZZ_MAX_LEN:-8192} ;;
esac

bash scripts/install-deps.sh
export CCACHE_BASEDIR=$ROOT CCACHE_DIR=${CCACHE_DIR:-$HOME/.ccache}
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [ -z "${FUZZ_NO_BUILD:-}" ]; then
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    "${launcher[@]}" -DSTYLC_FUZZ=ON -DSTYLC_SANITIZE=ON -DSTYLC_WITH_RUNTIME=ON -DSTYLC_WITH_BENCH=OFF >/dev/null
  # stylc and the image module: the manifest target's artifacts, and EXR/TIFF reading.
  cmake --build "$BUILD" -j "$JOBS" --target "stylc_fuzz_$TARGET" stylc stylc_image >/dev/null
fi
fuzzer=$BUILD/bin/stylc_fuzz_$TARGET
export STYLC_IMAGE_MODULE=${STYLC_IMAGE_MODULE:-$(find "$BUILD" -name 'libstylc_image.so' | head -n 1)}
export FUZZ_DIR=$BUILD/units-$TARGET
mkdir -p "$FUZZ_DIR"

# Seeds are copied: libFuzzer writes new units into the first corpus folder only, but keeping the
# repository's files out of its reach costs nothing.
seeds=$BUILD/seeds-$TARGET corpus=$BUILD/corpus-$TARGET artifacts=$BUILD/artifacts-$TARGET logs=$BUILD/logs-$TARGET
rm -rf "$seeds" "$artifacts" "$logs"
mkdir -p "$seeds" "$corpus" "$artifacts" "$logs"
dict=()
case "$TARGET" in
  compile | front_end | structured)
    dict=(-dict=tests/fuzz/style.dict)
    for f in styles/*.yaml tests/golden/good/*.yaml tests/golden/bad/*.yaml tests/fuzz/regressions/*; do
      [ -f "$f" ] || continue
      case "$f" in *.md) continue ;; esac
      cp "$f" "$seeds/$(echo "$f" | tr / _)"
    done ;;
  gltf) python3 tests/fuzz/make_seeds.py gltf "$seeds" ../shared/meshes ;;
  obj) python3 tests/fuzz/make_seeds.py obj "$seeds" ;;
  image)
    cp tests/golden/good/ramps/*.png "$seeds/"
    oiiotool --pattern fill:topleft=0,0,0:topright=1,0,0:bottomleft=0,0,1:bottomright=1,0,1 24x20 3 -d uint8 -o "$seeds/rgb8.png"
    oiiotool "$seeds/rgb8.png" -d uint16 -o "$seeds/rgb16.png"
    oiiotool "$seeds/rgb8.png" --ch R -o "$seeds/grey.png"
    oiiotool "$seeds/rgb8.png" -d half -o "$seeds/scanline.exr"
    oiiotool "$seeds/rgb8.png" -d float --tile 16 16 -o "$seeds/tiled.exr"
    oiiotool "$seeds/rgb8.png" --tile 16 16 -o "$seeds/tiled.tif"
    oiiotool "$seeds/rgb8.png" -o "$seeds/strips.tif" ;;
  manifest)
    # Every example style compiled into one folder; the target writes its units there too.
    export FUZZ_MANIFEST_DIR=$BUILD/manifests
    rm -rf "$FUZZ_MANIFEST_DIR" && mkdir -p "$FUZZ_MANIFEST_DIR"
    "$BUILD/bin/stylc" styles/*.yaml --target spirv --out-dir "$FUZZ_MANIFEST_DIR" >/dev/null
    cp "$FUZZ_MANIFEST_DIR"/*.json "$seeds/" ;;
esac
corpus_before=$(find "$corpus" -type f | wc -l)

# No leak or report is suppressed: the Debian libraries the compiler links have been clean so far.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The working directory is the repository root: fuzz inputs are compiled as
# tests/golden/good/fuzz.yaml, so the seeds' relative images resolve.
# CPU seconds of this shell's finished children (cutime + cstime), to report the fuzzer's own.
children_cpu() { awk '{ printf "%d", ($16 + $17) / 100 }' /proc/$$/stat; }
cpu_before=$(children_cpu)
start=$(date +%s)
segment=0
while :; do
  left=$((start + FUZZ_SECONDS - $(date +%s)))
  [ "$left" -gt 0 ] || break
  segment=$((segment + 1))
  set +e
  nice -n "$NICE" "$fuzzer" -max_total_time="$left" -timeout="$TIMEOUT_SECONDS" \
    -report_slow_units="$SLOW_SECONDS" -rss_limit_mb="$RSS_MB" -max_len="$MAX_LEN" "${dict[@]}" \
    -artifact_prefix="$artifacts/" -print_final_stats=1 "$corpus" "$seeds" >"$logs/run$segment.log" 2>&1
  status=$?
  set -e
  echo "fuzz: segment $segment ended with status $status"
  [ "$status" -ne 0 ] || break
  [ "$segment" -lt 50 ] || break  # the same bug again and again: stop, the report shows it
done
end=$(date +%s)
elapsed=$((end - start))
cpu_seconds=$(($(children_cpu) - cpu_before))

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
| Target | \`stylc_fuzz_$TARGET\` |
| Command | \`FUZZ_SECONDS=$FUZZ_SECONDS bash scripts/fuzz.sh $TARGET\` (\`nice -n $NICE\`, one process, -timeout=$TIMEOUT_SECONDS, -max_len=$MAX_LEN) |
| CPU time | ${cpu_seconds} s of the fuzzer's own (user + system) in ${elapsed} s wall: the rest went to other work on the machine |
| Run length | ${elapsed} s in $segment libFuzzer run(s) |
| Executions | $execs |
| Executions per second | $exec_per_s |
| Coverage (libFuzzer cov / ft, last status line) | ${cov:-?} / ${ft:-?} |
| Corpus | $corpus_before files before, $corpus_files after ($corpus_kb KiB, build-fuzz/corpus-$TARGET); $new_units new units this run |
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
  python3 scripts/replace-doc-section.py docs/fuzzing.md "<!-- fuzz-run:$TARGET:begin (scripts/fuzz.sh writes this) -->" "<!-- fuzz-run:$TARGET:end -->" "$summary"
  echo "docs/fuzzing.md updated"
fi
[ $((crashes + leaks + timeouts + ooms)) -eq 0 ]
