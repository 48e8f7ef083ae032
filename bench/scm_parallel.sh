#!/usr/bin/env bash
# The SCM soil's two-thread speed-up (issue 14, item 7): runs
# configs/scenarios/hmmwv_scm_1cm.yaml (or the scenario given) N times on one
# thread and N times on two (`motive run --threads 1 / 2`), alternating, and
# prints the median real-time factor of each, their ratio, and the step
# breakdown (`--profile`) of the median runs; then one run of each with the
# soil's own phases (MOTIVE_SCM_PROFILE=1, which reads the thread clocks, a
# system call each, several times an update: kept out of the timed runs).
# Fails if a two-thread run's CSV differs from the one-thread run's
# (results must be bitwise identical).  Needs an otherwise idle machine: two
# threads need two free cores, or the ratio means nothing (bench/scm_cpu.sh
# estimates it from thread clocks on a loaded one).
#   bench/scm_parallel.sh [N] [SCENARIO]      (after scripts/build.sh; N = 7)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
runs=${1:-7}
scenario=$(realpath "${2:-configs/scenarios/hmmwv_scm_1cm.yaml}")
cli=${MOTIVE_CLI:-$root/build/release/bin/motive}  # MOTIVE_CLI: another build (A/B comparisons)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # threads, run index (0: the soil's profile on, not timed)
  # in the temporary folder: the soil's field files go there too
  (cd "$out" && MOTIVE_SCM_PROFILE=$(( $2 == 0 )) "$cli" run "$scenario" --data-root "$root/configs" \
     --output "$out/t$1.csv" --threads "$1" --profile > "$out/t$1.$2.txt" 2> "$out/t$1.$2.err")
  (( $2 == 0 )) && return
  sed -n 's/.*real-time factor \([0-9.]*\),.*/\1/p' "$out/t$1.$2.txt" | head -1 | sed "s/$/ $2/" >> "$out/rtf$1"
}
for i in $(seq "$runs"); do
  # alternate which goes first, so that a drift of the machine's speed favours neither
  if (( i % 2 )); then run 1 "$i"; run 2 "$i"; else run 2 "$i"; run 1 "$i"; fi
  cmp -s "$out/t1.csv" "$out/t2.csv" || { echo "run $i: the 2-thread results differ from the 1-thread results" >&2; exit 1; }
done
median() { sort -n "$out/rtf$1" | awk -v n="$runs" 'NR == int((n + 1) / 2)'; }
read -r rtf1 at1 <<< "$(median 1)"
read -r rtf2 at2 <<< "$(median 2)"
echo "$(basename "$scenario"), median of $runs alternating runs each:"
echo "  1 thread:  real-time factor $rtf1   (all: $(sort -n "$out/rtf1" | cut -d' ' -f1 | tr '\n' ' '))"
echo "  2 threads: real-time factor $rtf2   (all: $(sort -n "$out/rtf2" | cut -d' ' -f1 | tr '\n' ' '))"
awk -v a="$rtf1" -v b="$rtf2" 'BEGIN { printf "  speed-up on 2 threads: %.2f x (results identical)\n", a / b }'
for t in 1 2; do
  at=$([ "$t" = 1 ] && echo "$at1" || echo "$at2")
  echo "median run on $t thread(s):"
  grep -E "^  (terrain|kernel step|tires|output|rest of the loop) " "$out/t$t.$at.txt" || true
done
for t in 1 2; do
  run "$t" 0
  echo "the soil's phases, a run on $t thread(s) with MOTIVE_SCM_PROFILE=1:"
  grep -E "^SCMTerrain" "$out/t$t.0.err" | sed 's/^/  /' || true
done
