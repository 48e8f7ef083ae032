#!/usr/bin/env bash
# Real-time factors of two builds of the CLI on one run, alternated, on one
# core: for A/B figures on a shared, loaded machine (each pair runs back to
# back, so load drifts touch both alike).  Prints each pair and the medians.
#   bench/rtf_ab.sh CLI_A CLI_B REPEATS -- ARGS...   (ARGS: as `motive run`)
# e.g. bench/rtf_ab.sh /tmp/base/bin/motive build/release/bin/motive 7 --
#        configs/scenarios/hmmwv_dlc.yaml --data-root configs --data-root ../shared/chrono-vehicle-data
set -euo pipefail
a=$1 b=$2 n=$3
shift 3
[[ ${1:-} == -- ]] && shift
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
rtf() { "${pin[@]}" "$1" run "${@:2}" --threads 1 --output "$out/x.csv" 2>&1 | sed -n 's/.*wall: real-time factor \([0-9.]*\),.*/\1/p'; }
ra=() rb=()
for ((i = 0; i < n; ++i)); do
  ra+=("$(rtf "$a" "$@")")
  rb+=("$(rtf "$b" "$@")")
  echo "run $i: A ${ra[-1]}  B ${rb[-1]}"
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }
echo "median: A $(median "${ra[@]}")  B $(median "${rb[@]}")"
