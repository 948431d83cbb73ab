#!/usr/bin/env bash
# The conformance corpus (docs/conformance.md): every example style (deferred) and GENERATED
# styles of the random generator (default 300, seeds from SEED), each recorded on lavapipe by
# `stylrun --write-corpus` into OUT, then replayed there with `stylrun --check-corpus`. Writes
# the run's summary into docs/conformance.md unless CORPUS_NO_DOC is set.
#
#   bash scripts/conformance-corpus.sh [BUILD [OUT]]    # build/ and BUILD/corpus by default
#   GENERATED=20 CORPUS_NO_DOC=1 bash scripts/conformance-corpus.sh
#   BUILD/bin/stylrun --check-corpus OUT --device gpu    # the same corpus on another driver
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-$BUILD/corpus}
GENERATED=${GENERATED:-300}
SEED=${SEED:-200000}
SIZE=${SIZE:-128x128}
stylrun="$BUILD/bin/stylrun"
stylegen="$BUILD/bin/stylegen_run"
for tool in "$stylrun" "$stylegen"; do
  [[ -x $tool ]] || { echo "conformance-corpus: $tool was not built (make build)" >&2; exit 1; }
done
# A corpus is written whole: a fresh folder each run.
rm -rf "$OUT"
mkdir -p "$OUT"
styles=$(mktemp -d)
trap 'rm -rf "$styles"' EXIT
started=$(date +%s)
written=0
refused=()
# stylrun refuses an entry that fails on lavapipe itself: such a frame tests nothing, and every
# style belongs in the corpus, so a refusal is a failure of the run (listed, after the others are
# written, and the exit status is 1). The validator's rule covers hard map steps a value map
# feeds (docs/conformance.md), where seeds 200089 and 200206 used to be refused.
record() {
  local name=$1
  shift
  if "$stylrun" "$@" --size "$SIZE" --write-corpus "$OUT/$name" >/dev/null 2>"$styles/error"; then
    written=$((written + 1))
  else
    refused+=("$name")
    sed 's/^/  /' "$styles/error" >&2
  fi
}
for style in styles/*.yaml; do
  record "$(basename "$style" .yaml)" "$style" --mesh builtin:knot
done
for ((i = 0; i < GENERATED; i++)); do
  seed=$((SEED + i))
  "$stylegen" --print "$seed" >"$styles/gen-$seed.yaml"
  # From the view the generator gives the style ("check with --mesh M --orbit AZ,EL"), on the
  # knot: every view of it covers pixels (the generator's plane, seen from behind, covers none),
  # and it has the curvature and thickness a plane lacks.
  orbit=$(sed -n '1s/.*--orbit \([-0-9.]*,[-0-9.]*\).*/\1/p' "$styles/gen-$seed.yaml")
  record "gen-$seed" "$styles/gen-$seed.yaml" --mesh builtin:knot ${orbit:+--camera "$orbit"}
done
echo "conformance-corpus: $written entries written, ${#refused[@]} refused${refused:+: ${refused[*]}}"
write_s=$(($(date +%s) - started))
table="$OUT/lavapipe.txt"
status=0
"$stylrun" --check-corpus "$OUT" >"$table" || status=$?
((${#refused[@]} == 0)) || status=1
check_s=$(($(date +%s) - started - write_s))
tail -1 "$table"
grep -E ' FAIL' "$table" | head -20 || true
if [[ -z ${CORPUS_NO_DOC:-} ]]; then
  passes=$(awk 'NR > 2 && NF >= 6 && $2 ~ /^[0-9]+$/ { print $2 }' "$table" | sort -n | uniq -c |
    awk '{ printf "%s%d with %d pass%s", (NR > 1 ? ", " : ""), $1, $2, ($2 == 1 ? "" : "es") }')
  mesa=$(dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null || echo unknown)
  summary="Last run ($(date -u +%Y-%m-%d), $(nproc) cores, Mesa $mesa, lavapipe): $written entries from $(ls styles/*.yaml | wc -l) example styles (on the knot) and $GENERATED generated ones (seeds $SEED to $((SEED + GENERATED - 1)), each on the knot from the view the generator gives it), $SIZE: $passes. Refused because lavapipe itself does not pass them (the run fails on any): ${#refused[@]}${refused:+ (${refused[*]})}. Written in $write_s s, replayed in $check_s s.

\`\`\`
$(head -2 "$table")
...
$(tail -1 "$table")
\`\`\`"
  python3 scripts/replace-doc-section.py docs/conformance.md '<!-- corpus:begin -->' '<!-- corpus:end -->' "$summary"
fi
exit $status
