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
    return [(float(r["t"]), float(r["forward_speed"])) for r in csv.DictReader(open(f))]
a, b = read(sys.argv[1]), read(sys.argv[2])
da = {round(t, 6): v for t, v in a}
worst = 0.0
for t, v in b:
    if t > 2 and round(t, 6) in da and abs(v) > 0.5:
        worst = max(worst, abs(da[round(t, 6)] - v) / abs(v))
print(f"largest speed difference vs the quarter step (t > 2 s, samples): {100 * worst:.2f} %")
# the same over 1 s means (2-3 s, 3-4 s, ...): the track's speed ripples at
# the shoe-passing frequency (pitch 0.154 m: 3 Hz at 0.46 m/s), and two
# converged runs sample that ripple at slightly different phases, which the
# sample-by-sample figure reads as a difference of 1-2 % at low speed
def means(rows):
    w = {}
    for t, v in rows:
        if t > 2 + 1e-9:
            w.setdefault(int((t - 2 - 1e-9) // 1), []).append(v)
    return {k: sum(x) / len(x) for k, x in w.items() if len(x) > 1}
ma, mb = means(a), means(b)
worst_mean = max((abs(ma[k] - mb[k]) / abs(mb[k]) for k in mb if k in ma and abs(mb[k]) > 0.1), default=0.0)
print(f"largest difference of the 1 s mean speeds vs the quarter step (t > 2 s): {100 * worst_mean:.2f} %")
print("mean speeds [m/s] per second from 2 s (step / quarter): " +
      " ".join(f"{ma[k]:.3f}/{mb[k]:.3f}" for k in sorted(mb) if k in ma))
PY
