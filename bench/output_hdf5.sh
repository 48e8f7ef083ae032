#!/usr/bin/env bash
# The cost of `motive run --output run.h5` against the CSV (issue 15): the
# HMMWV double lane change (20 s, 50 Hz rows, 19 bodies, 4 tires), each
# output REPEATS times, printing the wall time, the real-time factor and the
# file sizes.  Timings on a shared machine are noisy: compare medians.
#   bench/output_hdf5.sh [BUILD_DIR] [REPEATS]
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/build/release}
repeats=${2:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # label, output args...
  local label=$1
  shift
  for i in $(seq "$repeats"); do
    line=$("$build/bin/motive" run "$src/configs/scenarios/hmmwv_dlc.yaml" --data-root "$src/configs" "$@" 2>/dev/null |
      grep "real-time factor")
    echo "$label run $i: $line"
  done
}
run csv --output "$out/run.csv"
run h5 --output "$out/run.h5"
run h5+csv --output "$out/both.h5" --csv "$out/both.csv"
ls -l "$out" | awk 'NR > 1 {print $NF ": " $5 " bytes"}'
