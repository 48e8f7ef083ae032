#!/usr/bin/env bash
# What towing costs (issue 16): the HMMWV at half throttle alone
# (configs/scenarios/hmmwv_half_throttle.yaml, cut to the trailer
# scenario's 10 s; it writes 500 rows a second, the trailer's 100) and with the Ultra Tow trailer
# (configs/scenarios/hmmwv_trailer.yaml), N runs each, alternating, on one
# core; prints the median real-time factors.  Timings are noisy on a shared
# machine: compare medians of several runs.
#   bench/trailer_rtf.sh [N]      (after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
cli=build/release/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
rtf() { sed -n 's/.*real-time factor \([0-9.]*\),.*/\1/p' "$1" | head -1; }
for i in $(seq "$runs"); do
  "${pin[@]}" "$cli" run configs/scenarios/hmmwv_half_throttle.yaml --data-root configs --output "$out/a.csv" \
    --set "Duration [s]=10" 2>/dev/null > "$out/a.txt"
  rtf "$out/a.txt" >> "$out/alone"
  "${pin[@]}" "$cli" run configs/scenarios/hmmwv_trailer.yaml --data-root configs --output "$out/t.csv" \
    2>/dev/null > "$out/t.txt"
  rtf "$out/t.txt" >> "$out/towing"
done
median() { sort -n "$1" | awk -v n="$runs" 'NR == int((n + 1) / 2)'; }
echo "median real-time factor of $runs runs (one core): HMMWV alone $(median "$out/alone"), towing $(median "$out/towing")"
