#!/usr/bin/env bash
# What --live costs the run's own computing: the HMMWV double lane change
# (configs/scenarios/hmmwv_dlc.yaml, its PathFollower driving, D s of it,
# default 10) N times each (default 3), without --live (the RTF motive
# reports: the loop's wall time over the simulated time) and with --live 0
# and nobody connected (the RTF of the computing alone, the pacing's sleeps
# left out, as `live view:` reports it at the end: the 60 frames a
# simulated second, their channel rows and their copies into the server's
# buffer), interleaved, on one core.  The live runs take D s of wall time
# each (real time).  Timings on a shared machine are noisy: repeat.
#   bench/live_overhead.sh [N] [D]     (after building the motive target)
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-3}
d=${2:-10}
cli=build/release/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
plain=() live=()
for i in $(seq "$n"); do
  "${pin[@]}" "$cli" run configs/scenarios/hmmwv_dlc.yaml --data-root configs --set "Duration [s]=$d" \
    --output "$out/plain.csv" > "$out/plain.log" 2>&1
  plain+=("$(python3 -c "import re; print(re.search(r'real-time factor ([0-9.]+),', open('$out/plain.log').read()).group(1))")")
  "${pin[@]}" "$cli" run configs/scenarios/hmmwv_dlc.yaml --data-root configs --set "Duration [s]=$d" \
    --output "$out/live.csv" --live 0 > "$out/live.log" 2>&1
  live+=("$(python3 -c "import re; print(re.search(r'real-time factor ([0-9.]+) without', open('$out/live.log').read()).group(1))")")
  echo "run $i: computing RTF ${plain[-1]} without --live, ${live[-1]} with --live (nobody connected)"
done
python3 - "${plain[*]}" "${live[*]}" <<'PY'
import statistics, sys
p, l = ([float(x) for x in a.split()] for a in sys.argv[1:3])
mp, ml = statistics.median(p), statistics.median(l)
print(f"median computing RTF: {mp:.4f} without, {ml:.4f} with --live: {100 * (ml - mp) / mp:+.1f} %")
PY
