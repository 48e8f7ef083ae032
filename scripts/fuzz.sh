#!/usr/bin/env bash
# Fuzzes every loader (issue 17): builds the `fuzz` preset (clang, libFuzzer,
# ASan, UBSan) and runs each target in turn, seeded from configs/ and
# ../shared/chrono-vehicle-data (when present) and tests/fuzz/seeds/.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]
#
# Each target runs until it reaches RUNS executions (default 10 million) or
# SECONDS (default 1800), whichever comes first, with the limits of the
# issue: -rss_limit_mb=2048 (out of memory), -timeout=1 (one input over 1 s
# is a hang), leaks reported by LeakSanitizer.  A crashing input lands in
# build/fuzz/artifacts/TARGET/; copy it to tests/fuzz/regressions/TARGET/
# once the loader is fixed.  The corpus each run grows is kept in
# build/fuzz/corpus/TARGET/ for the next run.  Ends with one line per
# target: status, executions, seconds, executions per second, coverage
# (libFuzzer's cov: and ft:), corpus, peak RSS and the slowest input.
# Exit status 1 when any target found a problem.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-1800}
shift || true
runs=${RUNS:-10000000}
all=(json yaml tir bmp obj driver_data path scenario)
targets=("$@")
((${#targets[@]})) || targets=("${all[@]}")
jobs=${FUZZ_BUILD_JOBS:-2}

cmake --preset fuzz -G Ninja >/dev/null
cmake --build build/fuzz -j"$jobs" --target $(printf 'fuzz_%s ' "${targets[@]}")

corpus_data=../shared/chrono-vehicle-data
out=build/fuzz
# seed folders of symbolic links (the data is read in place, never copied)
# seed_dir TARGET "FOLDER..." FIND-PREDICATES...
seed_dir() {
  local target=$1 roots=$2
  shift 2
  local dir=$out/seeds/$target
  rm -rf "$dir"
  mkdir -p "$dir"
  local n=0 f
  while IFS= read -r -d '' f; do
    ln -sf "$(realpath "$f")" "$dir/$n-$(basename "$f")"
    n=$((n + 1))
  done < <(find $roots \( "$@" \) -type f -print0 2>/dev/null | sort -z)
  echo "$dir"
}
seeds_of() {
  local roots=configs
  [ -d "$corpus_data" ] && roots+=" $corpus_data"
  case $1 in
    json) seed_dir json "$roots" -name '*.json' ;;
    yaml) seed_dir yaml "$roots" -name '*.yaml' -o -name '*.yml' ;;
    tir) seed_dir tir "$roots" -name '*.tir' ;;
    bmp) seed_dir bmp "tests/fuzz/seeds/bmp $roots" -name '*.bmp' ;;
    obj) seed_dir obj "$roots" -name '*.obj' ;;
    driver_data) seed_dir driver_data "$roots" -path '*driver*' -name '*.txt' ;;
    path) seed_dir path "$roots" -path '*path*' -name '*.txt' ;;
    scenario) seed_dir scenario configs/scenarios -name '*.yaml' ;;
  esac
}

# the loaders that read a path get the input as a file, rewritten at every
# execution: on a RAM file system when there is one (on the shared machine's
# disk fuzz_bmp spent two thirds of its time in the kernel, ~900 exec/s)
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
summary=()
status=0
for t in "${targets[@]}"; do
  seeds=$(seeds_of "$t")
  mkdir -p "$out/corpus/$t" "$out/artifacts/$t" "$out/logs"
  log=$out/logs/$t.log
  echo "== fuzz_$t: up to $runs executions or $seconds s (seeds: $(ls "$seeds" | wc -l) files)"
  start=$(date +%s)
  result=ok
  if ! "$out/fuzz/fuzz_$t" "$out/corpus/$t" "$seeds" -runs="$runs" -max_total_time="$seconds" \
      -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=1 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$out/artifacts/$t/" >"$log" 2>&1; then
    result=FAILED
    status=1
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5 || true
  fi
  elapsed=$(($(date +%s) - start))
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  slowest=$(sed -n 's/^stat::slowest_unit_time_sec: *//p' "$log" | tail -1)
  last=$(grep -E "^#[0-9]+" "$log" | grep "cov:" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<<"$last")
  summary+=("$(printf '%-12s %-7s %12s execs %6s s %7s exec/s  cov: %-6s ft: %-7s corpus: %-10s rss: %s MB  slowest: %s s' \
    "$t" "$result" "${executions:-?}" "$elapsed" "${rate:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" \
    "${rss:-?}" "${slowest:-?}")")
done
echo
echo "fuzz summary (logs in $out/logs/):"
printf '  %s\n' "${summary[@]}"
exit $status
