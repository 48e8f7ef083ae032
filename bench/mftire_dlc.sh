#!/usr/bin/env bash
# Wall time of the HMMWV double lane change (configs/scenarios/
# hmmwv_dlc_pac02.yaml, 20 s) with Pac02Tire and with MFTire (Magic Formula
# 6.1, plugins/tires/mf_tire) on two property sets: Motive's HMMWV .tir (the
# same MF 5.2 data Pac02Tire reads) and Chrono's FEDA 60 psi file
# (feda/tires/335_65R22_5_G275MSA_60psi.tir, a larger tire).  Each variant N
# times on one core; prints the median wall time, the real-time factor
# (wall / simulated) and the largest lateral offset of the chassis.  Noisy
# on a shared machine: compare medians.
#   bench/mftire_dlc.sh [N]    (after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
cli=build/release/bin/motive
corpus=../shared/chrono-vehicle-data
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
base=configs/scenarios/hmmwv_dlc_pac02.yaml
tire() {  # name, property file
  printf 'Name: HMMWV MFTire %s\nType: Tire\nTemplate: MFTire\nMass: 37.6\nInertia: [3.84, 6.69, 3.84]\n' "$1" \
    > "$out/tire_$1.yaml"
  printf 'TIR Specification File: %s\nCoefficient of Friction: 0.8\n' "$2" >> "$out/tire_$1.yaml"
  sed "s#Tire Input File: .*#Tire Input File: $out/tire_$1.yaml#" "$base" > "$out/$1.yaml"
}
cp "$base" "$out/pac02.yaml"
tire mf_hmmwv vehicles/hmmwv/HMMWV_Pac02Tire.tir
tire mf_feda feda/tires/335_65R22_5_G275MSA_60psi.tir
for name in pac02 mf_hmmwv mf_feda; do
  : > "$out/$name.walls"
  for i in $(seq "$runs"); do
    "${pin[@]}" "$cli" run "$out/$name.yaml" --data-root configs --data-root "$corpus" --output "$out/$name.csv" \
      >"$out/$name.err" 2>&1
    sed -n 's/.* in \([0-9.]*\) s wall.*/\1/p' "$out/$name.err" | tail -1 >> "$out/$name.walls"
  done
  median=$(sort -n "$out/$name.walls" | awk -v n="$runs" 'NR == int((n + 1) / 2)')
  ymax=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "y") c = i; next } { if ($c > m) m = $c } END { print m }' \
    "$out/$name.csv")
  printf '%-9s median wall %s s over %d runs, real-time factor %.4f, max lateral offset %s m\n' "$name" "$median" \
    "$runs" "$(echo "$median / 20" | bc -l)" "$ymax"
done
