#!/usr/bin/env bash
# The sanitizer job of CI (issue 17), after the release suite: builds the
# `debug-sanitize` preset (Debug, ASan + UBSan; ccache applies), only the
# libraries and test executables that the `fast` label needs
# (tests/fast_tests.cmake: kernel, config reader and registry, tire models,
# driver files, fuzz regressions), and runs `ctest -L fast` there.  UBSan
# stops at its first report (halt_on_error), LeakSanitizer reports leaks.
# Prints the build and the test time.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
targets=$(sed -e 's/#.*//' tests/fast_tests.cmake | grep -o '\btest_[A-Za-z0-9_]*' | sort -u)

start=$(date +%s)
cmake --preset debug-sanitize -G Ninja >/dev/null
# shellcheck disable=SC2086
cmake --build build/debug-sanitize -j"$jobs" --target $targets
built=$(date +%s)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
status=0
# the 19 MB one-line curve is the release suite's and the benchmark's
# (2 of the job's ~4 minutes under ASan)
ctest --test-dir build/debug-sanitize -L fast -E 'ConfigReader.MillionPointCurveOnOneLineKeepsColumns' \
  --output-on-failure -j"$jobs" --timeout 600 || status=$?
done_at=$(date +%s)
echo "sanitizer job: build $((built - start)) s, tests $((done_at - built)) s ($(wc -w <<<"$targets") test executables, label fast)"
exit $status
