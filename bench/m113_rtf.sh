#!/usr/bin/env bash
# The M113's real-time factor on its full-throttle run (issue 12's
# benchmark): configs/scenarios/m113_accel.yaml (11 simulated seconds) at
# the step given and at a quarter of it, each run once on one core; prints
# the wall times, the RTFs and the largest forward-speed difference between
# the two runs (relative to the quarter-step run's speed, over t > 2 s).
# Reference: Chrono::Vehicle's M113 (single pin, SMC, 5e-4 s) takes 74.0 s
# for 11 s, RTF 6.72.  Timings on a shared machine are noisy: repeat.
#   bench/m113_rtf.sh [STEP]      (after building the motive target)
set -euo pipefail
cd "$(dirname "$0")/.."
step=${1:-5e-4}
quarter=$(python3 -c "print($step / 4)")
cli=build/release/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
for h in "$step" "$quarter"; do
  timer=()
  [ -x /usr/bin/time ] && timer=(/usr/bin/time -f 'user %U' -o "$out/$h.time")
  sed "s/^Vehicle Step \[s\]: .*/Vehicle Step [s]: $h/" configs/scenarios/m113_accel.yaml > "$out/scenario_$h.yaml"
  start=$(date +%s.%N)
  "${timer[@]}" "${pin[@]}" "$cli" run "$out/scenario_$h.yaml" --data-root configs --output "$out/$h.csv" > "$out/$h.log" 2>&1 || {
    cat "$out/$h.log"; exit 1; }
  end=$(date +%s.%N)
  # user CPU time: the figure that depends least on what the other core runs
  user=$(sed -n 's/^user //p' "$out/$h.time" 2>/dev/null || true)
  python3 -c "w = $end - $start; u = '$user'; print(f'step {float(\"$h\"):.3g} s: wall {w:.1f} s for 11 s, RTF {w / 11:.3f}' + (f'; user CPU {float(u):.1f} s, RTF {float(u) / 11:.3f}' if u else ''))"
done
python3 - "$out/$step.csv" "$out/$quarter.csv" <<'PY'
import csv, sys
def read(f):
    rows = list(csv.DictReader(open(f)))
    return {round(float(r["t"]), 6): float(r["forward_speed"]) for r in rows}
a, b = read(sys.argv[1]), read(sys.argv[2])
worst = 0.0
for t, v in b.items():
    if t > 2 and t in a and abs(v) > 0.5:
        worst = max(worst, abs(a[t] - v) / abs(v))
print(f"largest speed difference vs the quarter step (t > 2 s): {100 * worst:.2f} %")
PY
