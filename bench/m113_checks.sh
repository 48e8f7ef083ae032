#!/usr/bin/env bash
# Issue 12's long M113 checks (minutes of CPU: not in the test suite), run
# with the CLI and evaluated by bench/m113_checks.py:
#   - parked: configs/scenarios/m113_parked.yaml (Chrono's M113, full brakes,
#     22 s, Newton's iterations): the chassis travel over the last 10 s;
#   - straight: the symmetric variant (M113_Vehicle_SinglePin_Symmetric.yaml)
#     at full throttle from rest, zero steering, 10 s, fast mode (a braked
#     start would slip its brakes in fast mode): lateral offset, speed, gears;
#   - turn: configs/scenarios/m113_turn.yaml with the symmetric variant
#     (steering 0.5 from 3.2 s): the circle radius against the kinematic one.
# Each run once, on one core where taskset exists; timings on a shared
# machine are noisy (repeat).
#   bench/m113_checks.sh [parked] [straight] [turn]   (default: all three)
set -euo pipefail
cd "$(dirname "$0")/.."
cli=build/release/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
which=("$@")
[ ${#which[@]} -eq 0 ] && which=(parked straight turn)
symmetric="Vehicle Input File=vehicles/m113/M113_Vehicle_SinglePin_Symmetric.yaml"
printf '  0.0    0.0    1.0    0.0\n 60.0    0.0    1.0    0.0\n' > "$out/full.txt"
printf '{"Name": "full throttle from rest", "Type": "Driver", "Template": "DataDriver", "Data File": "full.txt"}\n' \
  > "$out/full.json"
run() {  # name, scenario, extra --set options...
  local name=$1 scenario=$2
  shift 2
  local start end
  start=$(date +%s.%N)
  "${pin[@]}" "$cli" run "$scenario" --data-root configs "$@" --output "$out/$name.csv" > "$out/$name.log" 2>&1 || {
    cat "$out/$name.log"; exit 1; }
  end=$(date +%s.%N)
  python3 -c "print(f'$name: wall {$end - $start:.1f} s')"
}
csv=(- - -)
for w in "${which[@]}"; do
  case $w in
    parked) run parked configs/scenarios/m113_parked.yaml; csv[0]=$out/parked.csv ;;
    straight) run straight configs/scenarios/m113_turn.yaml --set "$symmetric" \
                --set "Driver Input File=$out/full.json" --set "Duration [s]=10"; csv[1]=$out/straight.csv ;;
    # every step (2 kHz): the sprocket speeds swing by +-1 rad/s as the pins
    # climb the teeth, and the turn needs their mean difference (0.1 rad/s)
    turn) run turn configs/scenarios/m113_turn.yaml --set "$symmetric" \
            --set 'Output={"File": "turn.csv", "Rate [Hz]": 2000}'; csv[2]=$out/turn.csv ;;
    *) echo "unknown check '$w' (parked, straight, turn)"; exit 2 ;;
  esac
done
python3 bench/m113_checks.py "${csv[@]}"
