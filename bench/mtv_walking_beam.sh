#!/usr/bin/env bash
# Chrono's MTV (mtv/vehicle/MTV_Vehicle_WalkingBeam.json: a rear unit whose
# tandem axles hang their springs from the Balancer's walking beams) through
# `motive run`: the scenario of tests/vehicles/test_mtv_vehicle.cpp (2 s
# parked, then 40 % throttle, 6 s) on flat rigid ground, N runs on one core;
# prints the median wall time and real-time factor, and the same for a copy
# of the file without "Subchassis Index" (springs on the rear chassis, no
# beams), for the balancer's cost, with each variant's parked tandem-axle
# loads (N, mean over 1.5-2 s).
#   bench/mtv_walking_beam.sh [N]      (after scripts/build.sh)
# Timings on a shared machine are noisy: compare medians of several runs.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
cli=build/release/bin/motive
corpus=$(cd .. && pwd)/shared/chrono-vehicle-data
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
printf '0 0 0 0\n2 0 0 0\n3 0 0.4 0\n6 0 0.4 0\n' > "$out/drive.txt"
echo '{"Name": "park, then straight", "Type": "Driver", "Template": "DataDriver", "Data File": "drive.txt"}' > "$out/drive.json"
# the same tree with the tandem axles' springs on the rear chassis
sed -e '/"Subchassis Index"/d' -e 's|"Chassis Index":  0,.*|"Chassis Index":  0,|' \
  "$corpus/mtv/vehicle/MTV_Vehicle_WalkingBeam.json" > "$out/MTV_NoBeam.json"
for vehicle in mtv/vehicle/MTV_Vehicle_WalkingBeam.json "$out/MTV_NoBeam.json"; do
  name=$(basename "$vehicle" .json)
  cat > "$out/$name.yaml" <<YAML
Vehicle Input File: $vehicle
Tire Input File: mtv/tire/FMTV_TMeasyTire.json
Engine Input File: mtv/powertrain/FMTV_EngineShafts.json
Transmission Input File: mtv/powertrain/FMTV_AutomaticTransmissionShafts.json
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: drive.json
Initial Location [m]: [-100, 0, 0.6]
Duration [s]: 6
Vehicle Step [s]: 2.0e-3
YAML
  rm -f "$out/walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" run "$out/$name.yaml" --data-root "$corpus" --data-root configs --output "$out/run.csv" 2>&1 |
      tr "\r" "\n" |
      sed -n "s/.* in \([0-9.]*\) s wall: real-time factor \([0-9.]*\), \([0-9.]*\) iterations.*/\1 \2 \3/p" >> "$out/walls"
  done
  loads=$(awk -F, 'NR == 1 {for (i = 1; i <= NF; ++i) c[$i] = i; next}
    $c["t"] >= 1.5 && $c["t"] <= 2.0 {f += $c["Fz_1L"] + $c["Fz_1R"]; r += $c["Fz_2L"] + $c["Fz_2R"]; n++}
    END {printf "tandem axles %.0f N and %.0f N (%+.2f %%)", f / n, r / n, 200 * (f - r) / (f + r)}' "$out/run.csv")
  sort -n "$out/walls" | awk -v n="$runs" -v v="$name" -v l="$loads" 'NR == int((n + 1) / 2) {printf "%-24s median wall %6.3f s, real-time factor %s, %s Newton iterations a step (%d runs); %s\n", v, $1, $2, $3, n, l}'
done
