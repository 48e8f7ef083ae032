#!/usr/bin/env bash
# Every wheeled vehicle of Chrono's corpus through configs/scenarios/
# straight_line.yaml (braked 2 s, then half throttle, zero steering, 10 s),
# with the first tire, engine and transmission `motive validate` lists as
# fitting it from its own folder (semi-empirical tires first), on one core,
# started 1 cm above where a first drop from 0.9 m, braked for 10 s, came
# to rest.
# Prints a Markdown table: vehicle, moving mass, settled chassis height,
# ground loads against the weight at rest (the drop's last 0.5 s, as
# test_corpus_drive), speed 5 s and 10 s after the
# throttle, the largest sideways drift from its line, downshifts, RTF; then
# the vehicles that do not validate, with the reason.  Timings are noisy on
# a shared machine: run it twice and compare.
#   bench/corpus_drive.sh [FILTER]   (after the motive target is built;
#   MOTIVE_CHRONO_DATA overrides ../shared/chrono-vehicle-data)
set -uo pipefail
cd "$(dirname "$0")/.."
filter=${1:-}
cli=build/release/bin/motive
corpus=${MOTIVE_CHRONO_DATA:-../shared/chrono-vehicle-data}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
echo "| vehicle | tire | mass [kg] | settled z [m] | loads/weight - 1 | v(5 s) [m/s] | v(10 s) [m/s] | drift [m] | downshifts | RTF |"
echo "|---|---|---|---|---|---|---|---|---|---|"
skipped=()
for f in $(cd "$corpus" && grep -rlE '"Template"\s*:\s*"WheeledVehicle"' --include=*.json . | sed 's|^\./||' | sort); do
  [[ -n $filter && $f != *$filter* ]] && continue
  if ! "$cli" validate "$f" --data-root "$corpus" >"$out/v.txt" 2>"$out/v.err"; then
    skipped+=("$f: $(grep -m1 -vE '^\s*$' "$out/v.err" | sed 's/(searched.*)//' | cut -c1-160)")
    continue
  fi
  pick() { sed -n "s/^  $1 Input File: \([^ ]*\) .*/\1/p" "$out/v.txt" | head -1; }
  tire=$(pick Tire); engine=$(pick Engine); trans=$(pick Transmission)
  sets=(--set "Vehicle Input File=$f" --set "Tire Input File=$tire")
  [[ -n $engine ]] && sets+=(--set "Engine Input File=$engine")
  [[ -n $trans ]] && sets+=(--set "Transmission Input File=$trans")
  # the start height: where a first drop from 0.9 m, braked for 10 s, came
  # to rest, plus 1 cm; the loads at rest are that drop's last 0.5 s (a
  # vehicle started in its design configuration still rocks at 2 s)
  z0=0.9
  rest_load=nan
  if "$cli" run configs/scenarios/straight_line.yaml --data-root "$corpus" --data-root configs "${sets[@]}" \
      --set "Duration [s]=10" --set "Initial Location [m]=[-480, 0, $z0]" \
      --set "Driver Input File=drivers/DataDriver_Brake.json" --output "$out/drop.csv" >"$out/drop.log" 2>&1; then
    z0=$(awk -F, 'END { printf "%.3f", $4 + 0.01 }' "$out/drop.csv")
    rest_load=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i ~ /^Fz_/) fz[++n] = i; next }
      $1 >= 9.5 - 1e-6 { for (k = 1; k <= n; ++k) s += $fz[k]; m++ } END { printf "%.6f", s / m }' "$out/drop.csv")
  fi
  sets+=(--set "Initial Location [m]=[-480, 0, $z0]")
  if ! "${pin[@]}" "$cli" run configs/scenarios/straight_line.yaml --threads 1 --data-root "$corpus" \
      --data-root configs "${sets[@]}" --output "$out/run.csv" >"$out/run.log" 2>&1; then
    echo "| $f | $(basename "$tire") | run failed: $(grep -m1 -iE 'error|fail|cannot|left' "$out/run.log" | cut -c1-120) |||||||"
    continue
  fi
  mass=$(sed -n 's/^moving mass: \([0-9.]*\) kg/\1/p' "$out/run.log")
  rtf=$(sed -n 's/.*real-time factor \([0-9.]*\),.*/\1/p' "$out/run.log" | tail -1)
  awk -F, -v m="$mass" -v name="$f" -v tire="$(basename "$tire")" -v rtf="$rtf" -v rest="$rest_load" '
    NR == 1 { for (i = 1; i <= NF; ++i) { c[$i] = i; if ($i ~ /^Fz_/) fz[++nfz] = i } next }
    {
      t = $c["t"]
      if (t <= 2.0 + 1e-6) { z2 = $c["z"]; y2 = $c["y"] }
      if (t > 2.0) { d = $c["y"] - y2; if (d < 0) d = -d; if (d > drift) drift = d
                     if ($c["gear"] < gear) down++ }
      gear = $c["gear"]
      if (t <= 7.0 + 1e-6) v5 = $c["forward_speed"]
      v10 = $c["forward_speed"]
    }
    END { printf "| %s | %s | %.0f | %.3f | %+.4f | %.2f | %.2f | %.3f | %d | %.4f |\n",
                 name, tire, m, z2, rest / (m * 9.81) - 1, v5, v10, drift, down, rtf }' "$out/run.csv"
done
echo
for s in "${skipped[@]}"; do echo "- not validating: $s"; done
