#!/usr/bin/env bash
# What `motive validate` costs on Chrono's HMMWV vehicle files (issue 17:
# the config reader's memory change must not slow reading down): the loop
# over hmmwv/vehicle/*.json, REPEATS times, each loop's wall and user+system
# time.  Each validate loads the plugins and reads some 20 small files; the
# machine is shared: compare the minimum of the repeats, and give two
# binaries (before, after) to interleave them.
#   bench/validate_corpus_time.sh [REPEATS] [MOTIVE...]
# Measured (issue 17, 2 shared cores loaded by builds, 5 interleaved
# repeats, 7 files): before (main at c0046dc) 1.95-2.00 s wall, 0.61-0.66 s
# user+sys; after 1.86-2.12 s wall, 0.61-0.67 s user+sys: the same within
# the noise (plugin loading dominates a validate of small files).
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-5}
shift || true
binaries=("$@")
[ ${#binaries[@]} -eq 0 ] && binaries=("$src/build/release/bin/motive")
corpus=${MOTIVE_CHRONO_DATA:-$src/../shared/chrono-vehicle-data}
for i in $(seq "$repeats"); do
  for motive in "${binaries[@]}"; do
    /usr/bin/time -f "$motive: %e s wall, %U s user, %S s sys" bash -c '
      for f in "$2"/hmmwv/vehicle/*.json; do "$1" validate "$f" --data-root "$2" > /dev/null 2>&1 || true; done
    ' _ "$motive" "$corpus"
  done
done
