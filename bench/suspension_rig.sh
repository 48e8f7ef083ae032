#!/usr/bin/env bash
# `motive suspension-rig`: the cost of the K&C sweeps (the default 21
# points a sweep: parallel and roll travel, steering, three compliance
# sweeps) and the kernel's step on each vehicle (no tires: the vehicle's
# bodies plus a post a wheel), and the step cost of the whole vehicle in
# `motive run` (5 s straight, TMeasy tires, on flat rigid ground), for one
# vehicle per suspension family: the HMMWV (double wishbones), a
# MacPherson car (Chrono's generic Vehicle_MacPhersonStruts) and a
# solid-axle truck (MAN 5t, SolidThreeLinkAxle).  N runs each on one core;
# prints medians.  A template must not make the step superlinear in the
# bodies it adds: compare us/step per body.
#   bench/suspension_rig.sh [N]      (after scripts/build.sh or the motive target)
# Timings on a shared machine are noisy: compare medians of several runs.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
cli=$PWD/build/release/bin/motive
corpus=$(cd .. && pwd)/shared/chrono-vehicle-data
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)

echo "K&C sweeps (suspension-rig, default sweeps; wall time of the sweeps, kernel step with posts, no tires)"
while read -r name vehicle axle steering height; do
  cat > "$out/$name.yaml" <<YAML
Name: $name
Vehicle Input File: $vehicle
Test Axle Indices: [$axle]
Test Steering Indices: [$steering]
Initial Ride Height: $height
Displacement Limit: 0.1
YAML
  rm -f "$out/walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" suspension-rig "$out/$name.yaml" --data-root "$corpus" --output "$out/rig.csv" 2>/dev/null |
      sed -n 's/.*; \([0-9]*\) bodies, \([0-9]*\) steps in \([0-9.]*\) s wall (\([0-9.]*\) us\/step, \([0-9.]*\) Newton.*/\3 \4 \1 \2 \5/p' >> "$out/walls"
  done
  sort -n "$out/walls" | awk -v n="$runs" -v v="$name" 'NR == int((n + 1) / 2) {printf "%-12s sweeps %6.2f s wall, %d steps, %6.1f us/step, %.2f iterations/step, %d bodies, %5.2f us per iteration and body (median of %d)\n", v, $1, $4, $2, $5, $3, $2 / $5 / $3, n}'
done <<LIST
hmmwv hmmwv/vehicle/HMMWV_Vehicle.json 0 0 0.5
macpherson generic/vehicle/Vehicle_MacPhersonStruts.json 0 0 0.5
man_5t MAN_Kat1/vehicle/MAN_5t_Vehicle_4WD.json 0 0 0.6
LIST

echo "whole vehicle (motive run, 5 s straight, 2 ms vehicle step, 1 ms tire step)"
printf '0.0 0 0 1\n2.0 0 0 1\n2.5 0 0.4 0\n20 0 0.4 0\n' > "$out/inputs.txt"
echo '{ "Name": "straight", "Type": "Driver", "Template": "DataDriver", "Data File": "inputs.txt" }' > "$out/driver.json"
echo '{ "Name": "flat", "Type": "Terrain", "Template": "RigidTerrain", "Patches": [ { "Location": [0, 0, 0],
  "Orientation": [1, 0, 0, 0], "Geometry": { "Dimensions": [400, 40, 1] },
  "Contact Material": { "Coefficient of Friction": 0.9, "Coefficient of Restitution": 0.01 } } ] }' > "$out/terrain.json"
generic="hmmwv/tire/HMMWV_TMeasyTire.json generic/powertrain/EngineShafts.json generic/powertrain/AutomaticTransmissionShafts.json"
while read -r name vehicle tire engine transmission z; do
  cat > "$out/$name.yaml" <<YAML
Vehicle Input File: $vehicle
Tire Input File: $tire
Engine Input File: $engine
Transmission Input File: $transmission
Terrain Input File: terrain.json
Driver Input File: driver.json
Initial Location [m]: [0, 0, $z]
Duration [s]: 5
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3
YAML
  rm -f "$out/walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" run "$out/$name.yaml" --data-root "$corpus" --output "$out/run.csv" 2>&1 | tr "\r" "\n" |
      sed -n "s/.* in \([0-9.]*\) s wall: real-time factor \([0-9.]*\).*/\1 \2/p" >> "$out/walls"
  done
  sort -n "$out/walls" | awk -v n="$runs" -v v="$name" 'NR == int((n + 1) / 2) {printf "%-12s %6.3f s wall, real-time factor %s, %6.1f us/step (2500 steps; median of %d)\n", v, $1, $2, 1e6 * $1 / 2500, n}'
done <<LIST
hmmwv hmmwv/vehicle/HMMWV_Vehicle.json $generic 0.5
macpherson generic/vehicle/Vehicle_MacPhersonStruts.json $generic 0.75
man_5t MAN_Kat1/vehicle/MAN_5t_Vehicle_4WD.json MAN_Kat1/tire/MAN_5t_TMeasyTire.json MAN_Kat1/powertrain/MAN_7t_EngineSimpleMap.json MAN_Kat1/powertrain/MAN_7t_AutomaticTransmissionSimpleMap.json 0.7
LIST
