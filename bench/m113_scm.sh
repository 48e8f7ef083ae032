#!/usr/bin/env bash
# configs/scenarios/m113_scm.yaml (issue 12): the single-pin M113 on the
# hmmwv_scm soil (5 cm grid), half throttle for 8 s, one run on one core
# (the soil's field files go to a temporary folder): prints the wall time,
# the real-time factor with `motive run --profile`'s split, the distance
# driven, the final speed and the chassis height's lowest point (it starts
# at 0.6 m; on rigid ground it rests near 0.59 m, so the drop is about the
# sinkage).  Timings on a shared machine are noisy: repeat.
#   bench/m113_scm.sh          (after building the motive target)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/release/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
sed "s#^  Prefix: .*#  Prefix: $out/soil#" configs/terrain/scm_50x50.yaml > "$out/soil.yaml"
sed "s#^Terrain Input File: .*#Terrain Input File: $out/soil.yaml#" configs/scenarios/m113_scm.yaml > "$out/scenario.yaml"
start=$(date +%s.%N)
"${pin[@]}" "$cli" run "$out/scenario.yaml" --data-root configs --output "$out/run.csv" --threads 1 --profile \
  > "$out/run.log" 2>&1 || { tail -c 2000 "$out/run.log"; exit 1; }
end=$(date +%s.%N)
tr '\r' '\n' < "$out/run.log" | grep -v '^\[' | grep -E 'simulated|kernel step|terrain|force elements|factorization'
python3 - "$out/run.csv" "$start" "$end" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
wall = float(sys.argv[3]) - float(sys.argv[2])
x0, x1 = float(rows[0]["x"]), float(rows[-1]["x"])
zmin = min(float(r["z"]) for r in rows)
print(f"wall {wall:.1f} s for {rows[-1]['t'][:5]} s; {x1 - x0:.2f} m forward, {float(rows[-1]['forward_speed']):.2f} m/s "
      f"at the end; chassis lowest at z = {zmin:.3f} m")
PY
