#!/usr/bin/env bash
# What --replay (and --povray) add to the 20 s HMMWV double lane change's
# real-time factor (issue 15's benchmark: under 5 % for --replay): runs
# configs/scenarios/hmmwv_dlc.yaml N times each (default 3) without and
# with the option, interleaved, on one core, and prints each run's RTF as
# motive reports it (the loop's wall time, which includes recording the
# frames, over the simulated time), the wall time of the whole process
# (which also includes writing the page at the end), the medians and the
# page's size.  Timings on a shared machine are noisy: repeat.
#   bench/replay_rtf.sh [N] [--povray]     (after building the motive target)
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-3}
extra=(--replay)
[ "${2:-}" = "--povray" ] && extra=(--povray)
cli=build/release/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
run() {  # tag, arguments...
  local tag=$1; shift
  local start end
  start=$(date +%s.%N)
  "${pin[@]}" "$cli" run configs/scenarios/hmmwv_dlc.yaml --data-root configs --output "$out/$tag.csv" "$@" \
    > "$out/$tag.log" 2>&1 || { cat "$out/$tag.log"; exit 1; }
  end=$(date +%s.%N)
  python3 -c "import re; s = open('$out/$tag.log').read(); print(re.search(r'real-time factor ([0-9.]+),', s).group(1), $end - $start)"
}
plain=() with=() plain_wall=() with_wall=()
for i in $(seq "$n"); do
  read -r r w < <(run plain_$i); plain+=("$r"); plain_wall+=("$w")
  if [ "${extra[0]}" = "--replay" ]; then target="$out/replay_$i.html"; else target="$out/pov_$i"; fi
  read -r r w < <(run with_$i "${extra[@]}" "$target"); with+=("$r"); with_wall+=("$w")
  echo "run $i: RTF ${plain[-1]} plain, ${with[-1]} with ${extra[0]}; process wall ${plain_wall[-1]} s, ${with_wall[-1]} s"
done
python3 - "${plain[*]}" "${with[*]}" "${plain_wall[*]}" "${with_wall[*]}" "${extra[0]}" <<'PY'
import statistics, sys
p, w, pw, ww = ([float(x) for x in a.split()] for a in sys.argv[1:5])
mp, mw = statistics.median(p), statistics.median(w)
print(f"median RTF: {mp:.4f} plain, {mw:.4f} with {sys.argv[5]} ({100 * (mw / mp - 1):+.1f} %)")
mpw, mww = statistics.median(pw), statistics.median(ww)
print(f"median process wall: {mpw:.2f} s plain, {mww:.2f} s with {sys.argv[5]} ({100 * (mww / mpw - 1):+.1f} %)")
PY
ls -la "$out"/*.html 2>/dev/null | awk 'NR==1 {printf "page size: %.2f MB\n", $5 / 1e6}' || true
