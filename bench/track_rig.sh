#!/usr/bin/env bash
# `motive track-rig`: the cost of the M113 example (configs/rigs/
# m113_track_rig.yaml: settle, posts 0 and 2 in turn, all five posts, five
# points each; 83 bodies with the posts) at the example's 1 ms step and at
# the M113 scenarios' 0.5 ms.  N runs each on one core; prints medians of
# the wall time, us/step and Newton iterations a step.
#   bench/track_rig.sh [N]      (after the motive target)
# Timings on a shared machine are noisy: compare medians of several runs.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
cli=$PWD/build/release/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
for step in 1.0e-3 5.0e-4; do
  rm -f "$out/walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" track-rig configs/rigs/m113_track_rig.yaml --data-root configs --set "Step [s]=$step" \
      --output "$out/rig.csv" --report "$out/rig.html" 2>/dev/null |
      sed -n 's/.*; \([0-9]*\) bodies, \([0-9]*\) steps in \([0-9.]*\) s wall (\([0-9.]*\) us\/step, \([0-9.]*\) Newton.*/\3 \4 \1 \2 \5/p' >> "$out/walls"
  done
  sort -n "$out/walls" | awk -v n="$runs" -v s="$step" 'NR == int((n + 1) / 2) {printf "step %s s: %7.1f s wall, %d steps, %7.1f us/step, %.2f iterations/step, %d bodies (median of %d)\n", s, $1, $4, $2, $5, $3, n}'
done
