#!/usr/bin/env bash
# Step cost of the M113 against shoes per side (issue 12): the single-pin
# M113 with its 63 shoes a side, and a copy whose shoes are halved along the
# belt (pitch 0.077 m, half the mass, 126 and 128 a side, the same running gear),
# each run for 1 simulated second braked on flat ground (after 0.5 s of
# settling the stepping cost is what a parked or driving run pays) with
# `motive run --profile`; prints the microseconds a step and the KKT size.
# A linear factorization shows as about twice the kernel time for twice the
# shoes.  Timings on a shared machine are noisy: repeat.
#   bench/m113_shoes.sh [SECONDS]      (after building the motive target; default 1.5)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/release/bin/motive
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
python3 - "$work" "${1:-1.5}" <<'PY'
import os, sys, yaml
work = sys.argv[1]
duration = sys.argv[2]
src = "configs/vehicles/m113"
def load(name):
    return yaml.safe_load(open(os.path.join(src, name)))
def dump(d, name):
    yaml.safe_dump(d, open(os.path.join(work, name), "w"), sort_keys=False)
shoe = load("M113_TrackShoeSinglePin.yaml")
s = shoe["Shoe"]
s["Pitch"] /= 2
s["Mass"] /= 2
s["Inertia"] = [v / 2 for v in s["Inertia"]]
c = shoe["Contact"]["Cylinder Shape"]
c["Front Offset"] /= 2
c["Rear Offset"] /= 2
for sh in shoe["Contact"]["Shoe Shapes"]:
    sh["Location"][0] /= 2
    sh["Dimensions"][0] /= 2
dump(shoe, "shoe_half.yaml")
for side in ("Left", "Right"):
    a = load(f"M113_TrackAssemblySinglePin_{side}.yaml")
    a["Track Shoes"]["Input File"] = os.path.join(work, "shoe_half.yaml")
    a["Track Shoes"]["Number Shoes"] *= 2  # 126 left, 128 right
    dump(a, f"assembly_{side}.yaml")
v = load("M113_Vehicle_SinglePin.yaml")
for k, side in enumerate(("Left", "Right")):
    v["Track Assemblies"][k]["Input File"] = os.path.join(work, f"assembly_{side}.yaml")
dump(v, "vehicle_126.yaml")
for name, vehicle in (("63", "vehicles/m113/M113_Vehicle_SinglePin.yaml"), ("126", os.path.join(work, "vehicle_126.yaml"))):
    open(os.path.join(work, f"scenario_{name}.yaml"), "w").write(f"""Name: M113 {name} shoes a side
Vehicle Input File: {vehicle}
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: drivers/DataDriver_Brake.json
Initial Location [m]: [0, 0, 0.6]
Duration [s]: {duration}
Vehicle Step [s]: 5.0e-4
""")
PY
for n in 63 126; do
  "${pin[@]}" "$cli" run "$work/scenario_$n.yaml" --data-root configs --output "$work/$n.csv" --profile > "$work/$n.txt" 2>&1 || {
    cat "$work/$n.txt"; exit 1; }
  echo "== $n shoes a side"
  grep -E "steps|kernel step|factorization|solves|force elements|matrix assembly|constraints" "$work/$n.txt" || cat "$work/$n.txt"
done
