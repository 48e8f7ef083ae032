#!/usr/bin/env bash
# What `motive run --checkpoint-at T FILE` and `--restart FILE` cost (issue
# 17): for the HMMWV DLC (TMeasy, 20 s) and the HMMWV on 5 cm and 1 cm SCM
# soil (10 s), the wall time of the plain run, of the run writing a
# checkpoint half-way and of the restart from it, REPEATS times each, and
# the checkpoint files' sizes.  Writing or reading a checkpoint hashes the
# executable and every plugin library found (some 10 MB) besides the state
# itself.  Timings on a shared machine are noisy: compare medians.
#   bench/checkpoint_restart.sh [BUILD_DIR] [REPEATS]
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/build/release}
repeats=${2:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
wall() {  # command...: its wall time, s
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
for case in "hmmwv_dlc 20 10" "hmmwv_scm 10 5" "hmmwv_scm_1cm 10 5"; do
  set -- $case
  name=$1 duration=$2 at=$3
  common=("$build/bin/motive" run "$src/configs/scenarios/$name.yaml" --data-root "$src/configs"
          --set "Duration [s]=$duration")
  for i in $(seq "$repeats"); do
    plain=$(wall "${common[@]}" --output "$out/$name.csv")
    ckpt=$(wall "${common[@]}" --output "$out/$name.ckpt.csv" --checkpoint-at "$at" "$out/$name.ckpt")
    restart=$(wall "${common[@]}" --output "$out/$name.restart.csv" --restart "$out/$name.ckpt")
    echo "$name run $i: plain ${plain} s, with a checkpoint at $at s ${ckpt} s, restart from it ${restart} s"
  done
  echo "$name: checkpoint at $at s: $(stat -c %s "$out/$name.ckpt") bytes"
done
