#!/usr/bin/env bash
# Wall time of the HMMWV double lane change (configs/scenarios/hmmwv_dlc.yaml,
# its first DURATION seconds) with the stock powertrain and with the issue-16
# templates swapped in: Chrono's EngineSimple, AutomaticTransmissionSimpleCVT,
# and the MAN SimpleDrivelineXWD in place of the 4WD shafts driveline.  Each
# variant N times on one core; prints the median wall time and the final
# forward speed.  Timings are noisy on a shared machine: compare medians.
#   bench/powertrain_variants.sh [N] [DURATION]    (after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
duration=${2:-8}
cli=build/release/bin/motive
corpus=../shared/chrono-vehicle-data
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
base=configs/scenarios/hmmwv_dlc.yaml
sed "s#Input File: vehicles/hmmwv/HMMWV_Driveline4WD.yaml#Input File: MAN_Kat1/driveline/MAN_5t_DrivelineSimpleXWD.json#" \
  configs/vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml > "$out/vehicle_xwd.yaml"
variant() {  # name, then sed expressions on the scenario
  local name=$1; shift
  sed -e "s#Duration \[s\]: .*#Duration [s]: $duration#" "$@" "$base" > "$out/$name.yaml"
}
variant stock
variant engine_simple -e "s#Engine Input File: .*#Engine Input File: hmmwv/powertrain/HMMWV_EngineSimple.json#"
variant cvt -e "s#Engine Input File: .*#Engine Input File: hmmwv/powertrain/HMMWV_EngineSimple.json#" \
  -e "s#Transmission Input File: .*#Transmission Input File: hmmwv/powertrain/HMMWV_AutomaticTransmissionSimpleCVT.json#"
variant xwd -e "s#Vehicle Input File: .*#Vehicle Input File: $out/vehicle_xwd.yaml#" \
  -e "s#Transmission Input File: .*#Transmission Input File: hmmwv/powertrain/HMMWV_AutomaticTransmissionSimpleMap.json#" \
  -e "s#Engine Input File: .*#Engine Input File: hmmwv/powertrain/HMMWV_EngineSimple.json#"
for name in stock engine_simple cvt xwd; do
  : > "$out/$name.walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" run "$out/$name.yaml" --data-root configs --data-root "$corpus" --output "$out/$name.csv" \
      >"$out/$name.err" 2>&1
    sed -n 's/.* in \([0-9.]*\) s wall.*/\1/p' "$out/$name.err" | tail -1 >> "$out/$name.walls"
  done
  median=$(sort -n "$out/$name.walls" | awk -v n="$runs" 'NR == int((n + 1) / 2)')
  speed=$(tail -1 "$out/$name.csv" | cut -d, -f8)
  printf '%-14s median wall %s s of %s s simulated (%s runs); final forward speed %s m/s\n' \
    "$name" "$median" "$duration" "$runs" "$speed"
done
