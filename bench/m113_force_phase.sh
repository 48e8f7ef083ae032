#!/usr/bin/env bash
# The M113's force-element phase (issue 12): instructions a step of the
# kernel's force evaluation (contact stage, sprocket contacts, the other
# force elements) on m113_accel at 2.5e-4 s, counted by callgrind over
# 0.2 s of the accelerating run (a checkpoint at 2.0 s, restarted to 2.2 s:
# the settling at the start is not representative), then the --profile
# phase times of 3 s on one thread (wall time: noisy on a shared machine;
# repeat, and compare builds back to back).
#   bench/m113_force_phase.sh [BUILD_DIR]   (after building the motive target)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
cli=$build/bin/motive
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
edit() { sed "s/^Duration \[s\]: .*/Duration [s]: $1/; s/^Vehicle Step \[s\]: .*/Vehicle Step [s]: 2.5e-4/" configs/scenarios/m113_accel.yaml; }
edit 2.2 > "$out/m22.yaml"
edit 3 > "$out/m3.yaml"
"$cli" run "$out/m22.yaml" --data-root configs --output "$out/a.csv" --threads 1 --checkpoint-at 2.0 "$out/ck.bin" > /dev/null 2>&1
if command -v valgrind > /dev/null; then
  valgrind --tool=callgrind --callgrind-out-file="$out/cg.out" "$cli" run "$out/m22.yaml" --data-root configs \
    --output "$out/b.csv" --threads 1 --restart "$out/ck.bin" > /dev/null 2>&1
  callgrind_annotate --inclusive=yes "$out/cg.out" 2> /dev/null | python3 -c '
import re, sys
want = {"SystemImpl::evaluate_forces(": "force elements (all)", "ContactStage::update(motive::KinematicsView const&) ": "  contact stage",
        "fcl_collide(": "    FCL (cylinder-box MPR)", "SprocketContact::evaluate(": "  sprocket contacts", "SystemImpl::factor()": "factorization"}
steps = 800  # 0.2 s at 2.5e-4 s
for line in sys.stdin:
    for key, label in want.items():
        if key in line:
            n = int(line.split()[0].replace(",", ""))
            print(f"{label:32s} {n / steps / 1e6:7.3f} M instructions a step")
'
fi
"$cli" run "$out/m3.yaml" --data-root configs --output "$out/c.csv" --threads 1 --profile 2>&1 |
  grep -E "kernel step|force elements|factorization|solves|matrix assembly|constraints|integrator rest"
