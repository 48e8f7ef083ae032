#!/usr/bin/env bash
# Chrono's UAZBUS on SAE three-link leaf springs (UAZBUS_SAEVehicle: 13
# bodies a leaf-spring axle more than the plain leaf-spring axles), its
# replica (front axle a GenericWheeledSuspension) and the plain UAZBUS
# (ToeBarLeafspringAxle / LeafspringAxle: leaves as one spring each) for
# comparison: 8 s of the scenario of
# tests/vehicles/test_sae_leafspring_vehicles.cpp (4 s parked, then 40 %
# throttle) on flat rigid ground, N runs each on one core; prints each
# vehicle's median wall time, real-time factor and Newton iterations a step.
#   bench/sae_leafspring_vehicles.sh [N]      (after scripts/build.sh)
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
printf '0 0 0 0\n4 0 0 0\n5 0 0.4 0\n8 0 0.4 0\n' > "$out/inputs.txt"
echo '{ "Name": "straight", "Type": "Driver", "Template": "DataDriver", "Data File": "inputs.txt" }' > "$out/driver.json"
for vehicle in UAZBUS_Vehicle UAZBUS_SAEVehicle UAZBUS_SAEVehicle_replica; do
  cat > "$out/$vehicle.yaml" <<YAML
Vehicle Input File: uaz/vehicle/$vehicle.json
Tire Input File: uaz/tire/UAZBUS_TMeasyTireFront.json
Engine Input File: uaz/powertrain/UAZBUS_EngineSimpleMap.json
Transmission Input File: uaz/powertrain/UAZBUS_AutomaticTransmissionSimpleMap.json
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: driver.json
Initial Location [m]: [-100, 0, 0.5]
Duration [s]: 8
Vehicle Step [s]: 2.0e-3
YAML
  rm -f "$out/walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" run "$out/$vehicle.yaml" --data-root "$corpus" --data-root configs --output "$out/run.csv" 2>&1 |
      tr "\r" "\n" |
      sed -n "s/.* in \([0-9.]*\) s wall: real-time factor \([0-9.]*\), \([0-9.]*\) iterations.*/\1 \2 \3/p" >> "$out/walls"
  done
  sort -n "$out/walls" | awk -v n="$runs" -v v="$vehicle" 'NR == int((n + 1) / 2) {printf "%-26s median wall %6.3f s, real-time factor %s, %s Newton iterations a step (%d runs)\n", v, $1, $2, $3, n}'
done
