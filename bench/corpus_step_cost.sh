#!/usr/bin/env bash
# The kernel step's cost outside the factorization, for corpus vehicles
# through configs/scenarios/straight_line.yaml (12 s at 2 ms, fast mode, one
# core), with the first tire, engine and transmission `motive validate`
# lists (as bench/corpus_drive.sh, without its settling drop).  Prints per
# vehicle: fast mode's retries, the RTF and --profile's phases in us a step;
# with CALLGRIND=1 also valgrind's instruction counts of System::step, of
# the factorization and solves, and of the rest (the reliable measure on a
# loaded machine: wall times are noisy, repeat them).
#   bench/corpus_step_cost.sh [FILE...]   (default: issue 16's vehicles over
#   target; MOTIVE_CHRONO_DATA overrides ../shared/chrono-vehicle-data)
set -uo pipefail
cd "$(dirname "$0")/.."
cli=build/release/bin/motive
corpus=${MOTIVE_CHRONO_DATA:-../shared/chrono-vehicle-data}
files=("$@")
[[ ${#files[@]} -eq 0 ]] && files=(uaz/vehicle/UAZBUS_SAEVehicle.json uaz/vehicle/UAZBUS_SAEVehicle_replica.json
  generic/vehicle_multisteer/Vehicle_DualFront_Shared.json generic/vehicle_multisteer/Vehicle_DualFront_Independent.json
  generic/vehicle/Vehicle_SolidAxles.json generic/vehicle/Vehicle_HendricksonPRIMAXX.json
  hmmwv/vehicle/HMMWV_Vehicle_mapShock.json generic/vehicle/Vehicle_MultiLinks.json MAN_Kat1/vehicle/MAN_5t_Vehicle_4WD.json
  Polaris/Polaris.json hmmwv/vehicle/HMMWV_Vehicle_bushings.json generic/vehicle/Vehicle_DoubleWishbones_ARB.json)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
echo "| vehicle | retried | RTF | forces | constraints | assembly | factorization | solves | rest [us a step] |${CALLGRIND:+ step Ir | LDL Ir | rest Ir |}"
echo "|---|---|---|---|---|---|---|---|---|${CALLGRIND:+---|---|---|}"
for f in "${files[@]}"; do
  "$cli" validate "$f" --data-root "$corpus" >"$out/v.txt" 2>/dev/null || { echo "| $f | does not validate |"; continue; }
  pick() { sed -n "s/^  $1 Input File: \([^ ]*\) .*/\1/p" "$out/v.txt" | head -1; }
  sets=(--set "Vehicle Input File=$f" --set "Tire Input File=$(pick Tire)")
  [[ -n $(pick Engine) ]] && sets+=(--set "Engine Input File=$(pick Engine)")
  [[ -n $(pick Transmission) ]] && sets+=(--set "Transmission Input File=$(pick Transmission)")
  run=(run configs/scenarios/straight_line.yaml --threads 1 --data-root "$corpus" --data-root configs "${sets[@]}"
       --output "$out/run.csv")
  "${pin[@]}" "$cli" "${run[@]}" --profile >"$out/log" 2>&1 || { echo "| $f | run failed |"; continue; }
  us() { sed -n "s/^  $1 .* \([0-9.]*\) us a step.*/\1/p" "$out/log" | head -1; }
  retried=$(sed -n 's/^step control: \([0-9]*\) of.*/\1/p' "$out/log")
  rtf=$(sed -n 's/.*real-time factor \([0-9.]*\),.*/\1/p' "$out/log" | tail -1)
  kernel=$(us "kernel step")
  rest=$(awk -v k="$kernel" -v a="$(us "force elements")" -v b="$(us constraints)" -v c="$(us "matrix assembly")" \
    -v d="$(us factorization)" -v e="$(us solves)" 'BEGIN { printf "%.1f", k - a - b - c - d - e }')
  row="| $f | ${retried:-0} | $rtf | $(us "force elements") | $(us constraints) | $(us "matrix assembly") | $(us factorization) | $(us solves) | $rest |"
  if [[ -n ${CALLGRIND:-} ]]; then
    valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$cli" "${run[@]}" >/dev/null 2>&1
    ir() { callgrind_annotate --inclusive=yes "$out/cg" 2>/dev/null | grep -m1 -E "$1" | awk '{gsub(",", "", $1); print $1}'; }
    step=$(ir 'SystemImpl::step\(double\)'); ldl=$(ir 'SystemImpl::factor\(\)'); sol=$(ir 'SystemImpl::solve2\(')
    row+=" $step | $((ldl + sol)) | $((step - ldl - sol)) |"
  fi
  echo "$row"
done
