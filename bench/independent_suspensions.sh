#!/usr/bin/env bash
# Chrono's vehicles on the independent suspensions (MacPhersonStrut,
# SemiTrailingArm, MultiLink, ThreeLinkIRS): 11 s of the straight-line
# scenario of tests/vehicles/test_independent_suspension_vehicles.cpp
# (5 s braked, then 40 % throttle) on flat rigid ground, N runs each on one
# core; prints each vehicle's median wall time and real-time factor, and
# the double-wishbone generic vehicle's for comparison.
#   bench/independent_suspensions.sh [N]      (after scripts/build.sh)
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
printf '0.0 0 0 1\n5.0 0 0 1\n5.5 0 0.4 0\n20 0 0.4 0\n' > "$out/inputs.txt"
echo '{ "Name": "straight", "Type": "Driver", "Template": "DataDriver", "Data File": "inputs.txt" }' > "$out/driver.json"
echo '{ "Name": "flat", "Type": "Terrain", "Template": "RigidTerrain", "Patches": [ { "Location": [0, 0, 0],
  "Orientation": [1, 0, 0, 0], "Geometry": { "Dimensions": [400, 40, 1] },
  "Contact Material": { "Coefficient of Friction": 0.9, "Coefficient of Restitution": 0.01 } } ] }' > "$out/terrain.json"
generic="hmmwv/tire/HMMWV_TMeasyTire.json generic/powertrain/EngineShafts.json generic/powertrain/AutomaticTransmissionShafts.json 0.75"
while read -r name vehicle tire engine transmission z; do
  cat > "$out/$name.yaml" <<YAML
Vehicle Input File: $vehicle
Tire Input File: $tire
Engine Input File: $engine
Transmission Input File: $transmission
Terrain Input File: terrain.json
Driver Input File: driver.json
Initial Location [m]: [0, 0, $z]
Duration [s]: 11
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3
YAML
  rm -f "$out/walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" run "$out/$name.yaml" --data-root "$corpus" --output "$out/run.csv" 2>&1 | tr "\r" "\n" |
      sed -n "s/.* in \([0-9.]*\) s wall: real-time factor \([0-9.]*\), \([0-9.]*\) iterations.*/\1 \2 \3/p" >> "$out/walls"
  done
  sort -n "$out/walls" | awk -v n="$runs" -v v="$name" 'NR == int((n + 1) / 2) {printf "%-18s median wall %6.3f s, real-time factor %s, %s Newton iterations a step (%d runs)\n", v, $1, $2, $3, n}'
done <<LIST
double_wishbone generic/vehicle/Vehicle_DoubleWishbones.json $generic
macpherson generic/vehicle/Vehicle_MacPhersonStruts.json $generic
three_axles generic/vehicle/Vehicle_ThreeAxles.json $generic
semi_trailing_arm generic/vehicle/Vehicle_SemiTrailingArm.json $generic
multi_link generic/vehicle/Vehicle_MultiLinks.json $generic
three_link_irs generic/vehicle/Vehicle_ThreeLinkIRS.json $generic
vw_microbus VW_microbus/json/van_Vehicle.json VW_microbus/json/van_TMeasyTire.json VW_microbus/json/van_EngineSimpleMap.json VW_microbus/json/van_AutomaticTransmissionSimpleMap.json 0.45
LIST
