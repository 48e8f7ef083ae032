#!/usr/bin/env bash
# Chrono's generic Vehicle_HendricksonPRIMAXX: 11 s of straight-line driving
# (5 s parked, then 40 % throttle) on flat rigid ground with the generic
# Fiala tire and shafts powertrain, N runs on one core; prints the median
# wall time, real-time factor and Newton iterations a step, and the same for
# the generic solid-axle vehicle (Vehicle_SolidAxles) for comparison.
#   bench/hendrickson_primaxx.sh [N]      (after scripts/build.sh)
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
printf '0.0 0 0 0\n5.0 0 0 0\n5.5 0 0.4 0\n20 0 0.4 0\n' > "$out/inputs.txt"
echo '{ "Name": "straight", "Type": "Driver", "Template": "DataDriver", "Data File": "inputs.txt" }' > "$out/driver.json"
echo '{ "Name": "flat", "Type": "Terrain", "Template": "RigidTerrain", "Patches": [ { "Location": [0, 0, 0],
  "Orientation": [1, 0, 0, 0], "Geometry": { "Dimensions": [400, 40, 1] },
  "Contact Material": { "Coefficient of Friction": 0.9, "Coefficient of Restitution": 0.01 } } ] }' > "$out/terrain.json"
while read -r name vehicle; do
  cat > "$out/$name.yaml" <<YAML
Vehicle Input File: $vehicle
Tire Input File: generic/tire/FialaTire.json
Engine Input File: generic/powertrain/EngineShafts.json
Transmission Input File: generic/powertrain/AutomaticTransmissionShafts.json
Terrain Input File: terrain.json
Driver Input File: driver.json
Initial Location [m]: [0, 0, 0.5]
Duration [s]: 11
Vehicle Step [s]: 2.0e-3
YAML
  rm -f "$out/walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" run "$out/$name.yaml" --data-root "$corpus" --output "$out/run.csv" 2>&1 | tr "\r" "\n" |
      sed -n "s/.* in \([0-9.]*\) s wall: real-time factor \([0-9.]*\), \([0-9.]*\) iterations.*/\1 \2 \3/p" >> "$out/walls"
  done
  sort -n "$out/walls" | awk -v n="$runs" -v v="$name" 'NR == int((n + 1) / 2) {printf "%-20s median wall %6.3f s, real-time factor %s, %s Newton iterations a step (%d runs)\n", v, $1, $2, $3, n}'
done <<LIST
hendrickson_primaxx generic/vehicle/Vehicle_HendricksonPRIMAXX.json
solid_axles generic/vehicle/Vehicle_SolidAxles.json
LIST
