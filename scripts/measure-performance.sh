#!/usr/bin/env bash
# Regenerates docs/performance.md: lavapipe GPU time (timestamp queries) of every example style
# at 1920x1080 on builtin:knot, G-buffer and style pass apart, median of repeated frames after a
# warm-up frame. Figures are measured here and now; rerun on your machine to compare.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
REPEAT=${REPEAT:-9}
MESH=${MESH:-builtin:knot}
out=docs/performance.md
rows=""
device=""
for style in styles/*.yaml; do
  name=$(basename "$style" .yaml)
  result=$("$BUILD/bin/stylrun" "$style" --mesh "$MESH" --size 1920x1080 --repeat "$REPEAT")
  device=$(sed -n 's/^timing: .* on //p' <<<"$result")
  g=$(sed -n 's/^gbuffer ms: min \([0-9.]*\) median \([0-9.]*\) max \([0-9.]*\)/\2 (\1 – \3)/p' <<<"$result")
  s=$(sed -n 's/^style ms: min \([0-9.]*\) median \([0-9.]*\) max \([0-9.]*\)/\2 (\1 – \3)/p' <<<"$result")
  gb=$("$BUILD/bin/stylc" "$style" --emit-ir >/dev/null && python3 -c "import json,subprocess,sys; \
subprocess.run(['$BUILD/bin/stylc','$style','--target','spirv','-o','/tmp/stylc-perf.spv'],check=True); \
m=json.load(open('/tmp/stylc-perf.json')); print(', '.join(m['gbuffer']), '|', len(m['passes']), '|', sum(p['spirv_instructions'] for p in m['passes']))")
  IFS='|' read -r inputs passes instructions <<<"$gb"
  rows+="| $name | $inputs | $passes | $instructions | $g | $s |"$'\n'
done
cat > "$out" <<EOT
# Performance

Measured by \`scripts/measure-performance.sh\` (regenerate it rather than editing this file).

- Device: $device, \`LP_NUM_THREADS\` ${LP_NUM_THREADS:-unset (lavapipe uses every core)}
- Machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p' | head -1); $(date -u +%Y-%m-%d)
- Scene: \`$MESH\` auto-framed at 1920x1080, camera (30°, 20°); GPU timestamps around each
  pass; the first frame (where lavapipe JIT-compiles the shaders) is excluded; median of
  $REPEAT frames, with (min – max). This machine is shared and noisy: compare ratios measured in
  one run, not absolute times across runs. On lavapipe "GPU time" is CPU time.
- The style pass is drawn only over the screen rectangle the object can cover (scissor), since
  lavapipe shades masked-off pixels at full cost.

| style | G-buffer inputs | passes | SPIR-V instructions (unoptimized, all passes) | G-buffer ms | style passes ms |
|---|---|---|---|---|---|
$rows
Notes:
- The G-buffer time grows with the channels a style asks for: \`normal\` alone is one
  attachment; \`thickness\` adds a second (back-face) pass.
- Styles with \`curvature\` pay for the neighbour fetches of the normal-derivative stencil
  (four extra normal and depth fetches per pixel); it is the most expensive parametrization.
- Styles with \`lic\` run a pre-pass, one pass per smear and the style pass (the "passes"
  column); their time is the sum. Each LIC pass costs about 2·steps+1 bilinear samples of the
  noise, four texel fetches each, plus the coverage and depth checks.
EOT
echo "wrote $out"
