#!/usr/bin/env bash
# The M113's track variants and the Marder from Chrono's corpus (issue 12),
# each braked 1 s then full throttle 4 s on flat rigid ground
# (terrain/flat_300x20.yaml, drivers/DataDriver_M113_Accel.json), one run
# each on one core: prints the wall time, the real-time factor, the forward
# speed at 2, 3, 4 and 5 s and the step control's retries.  The M113s use
# Motive's M113 engine and transmission (configs/vehicles/m113), the Marder
# its corpus files.  The band-bushing M113 (105 + 106 treads with bushed web
# segments) runs at the same 5e-4 s step (Chrono's demo_VEH_M113_Band uses
# 5e-5 s).
# Timings on a shared machine are noisy: repeat.
#   bench/m113_variants.sh          (after building the motive target)
#   DURATION=0.3 bench/m113_variants.sh
set -euo pipefail
cd "$(dirname "$0")/.."
corpus=${CORPUS:-../shared/chrono-vehicle-data}
duration=${DURATION:-5}
cli=build/release/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
runs=("single-pin|M113/vehicle/M113_Vehicle_SinglePin.json|vehicles/m113/M113_EngineSimple.yaml|vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml|0.6|5e-4"
      "double-pin|M113/vehicle/M113_Vehicle_DoublePin.json|vehicles/m113/M113_EngineSimple.yaml|vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml|0.6|5e-4"
      "band-bushing|M113/vehicle/M113_Vehicle_BandBushing.json|vehicles/m113/M113_EngineSimple.yaml|vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml|0.6|5e-4"
      "Marder|Marder/vehicle/marder_sp_joints_shafts.json|Marder/powertrain/Marder_EngineSimple.json|Marder/powertrain/Marder_AutomaticTransmissionSimpleMap.json|0.9|5e-4")
for r in "${runs[@]}"; do
  IFS='|' read -r name vehicle engine transmission z step <<<"$r"
  cat > "$out/$name.yaml" <<YAML
Name: $name
Vehicle Input File: $vehicle
Engine Input File: $engine
Transmission Input File: $transmission
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: drivers/DataDriver_M113_Accel.json
Initial Location [m]: [-100, 0, $z]
Duration [s]: $duration
Vehicle Step [s]: $step
Output:
  Rate [Hz]: 50
Integrator:
  Mode: fast
YAML
  start=$(date +%s.%N)
  "${pin[@]}" "$cli" run "$out/$name.yaml" --data-root "$corpus" --data-root configs --output "$out/$name.csv" \
    --threads 1 > "$out/$name.log" 2>&1 || { tail -c 2000 "$out/$name.log"; exit 1; }
  end=$(date +%s.%N)
  python3 - "$name" "$out/$name.csv" "$start" "$end" "$duration" "$step" "$(tr '\r' '\n' < "$out/$name.log" | grep '^step control' || true)" <<'PY'
import csv, sys
name, f, start, end, duration, step, control = sys.argv[1:]
rows = list(csv.DictReader(open(f)))
def at(t):
    for r in rows:
        if float(r["t"]) >= t - 1e-9:
            return float(r["forward_speed"])
    return float(rows[-1]["forward_speed"])
wall = float(end) - float(start)
speeds = ", ".join(f"{at(t):.2f}" for t in (2, 3, 4, 5) if t <= float(duration) + 1e-9)
print(f"{name:13s} step {float(step):.3g} s: wall {wall:.1f} s for {duration} s, RTF {wall / float(duration):.2f}; "
      f"speed at 2,3,4,5 s: {speeds} m/s; {control.strip()}")
PY
done
