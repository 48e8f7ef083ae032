#!/usr/bin/env bash
# The SCM soil's two-thread speed-up from thread CPU times (issue 14, item
# 7), for a machine that other work loads: wall-time ratios there mean
# nothing, but a thread's CPU clock counts only the time it ran.
#
# Runs configs/scenarios/hmmwv_scm_1cm.yaml (or the scenario given) once on
# one thread and N times on two, each with MOTIVE_SCM_PROFILE_FILE (one line
# an update: the caller's CPU in the serial prepare and finish, each
# thread's CPU in its tasks as dealt, and whether every thread ran its own
# tasks: a preempted helper's tasks go to the caller).  Over the updates in
# which the two-thread runs were clean, update by update against the same
# updates on one thread, it prints the soil's CPU an update on one thread
# (serial + tasks), on two (serial + the tasks' total, the extra work two
# cores cost, and the busiest thread: the critical path) and the predicted
# speed-up of the whole step, taking the rest of the step (kernel step,
# tires, output...) from the one-thread run's --profile, or from REST_US
# (microseconds a step, e.g. REST_US=37, the idle machine's figure).  The
# fork-join itself (~1-6 us an update on an idle machine) is not in it.
# Fails if a two-thread run's CSV differs from the one-thread run's.
# NICE="nice -n -10" runs the runs so (more updates in which both threads
# run on a loaded machine); MOTIVE_CLI=path another build's motive.
#   bench/scm_cpu.sh [N] [SCENARIO]      (after scripts/build.sh; N = 3)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
runs=${1:-3}
scenario=$(realpath "${2:-configs/scenarios/hmmwv_scm_1cm.yaml}")
cli=${MOTIVE_CLI:-$root/build/release/bin/motive}  # MOTIVE_CLI: another build (A/B comparisons)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # threads, tag
  (cd "$out" && ${NICE:-} env MOTIVE_SCM_PROFILE=1 MOTIVE_SCM_PROFILE_FILE="$out/u$1.$2.txt" "$cli" run "$scenario" \
     --data-root "$root/configs" --output "$out/t$1.csv" --threads "$1" --profile > "$out/t$1.$2.txt" 2> "$out/t$1.$2.err")
  echo "  $1 thread(s), run $2: $(uptime | sed 's/.*load/load/')" >&2
}
echo "$(basename "$scenario"): 1 run on one thread, $runs on two" >&2
run 1 1
for i in $(seq "$runs"); do
  run 2 "$i"
  cmp -s "$out/t1.csv" "$out/t2.csv" || { echo "run $i: the 2-thread results differ from the 1-thread results" >&2; exit 1; }
done
python3 - "$out" "$runs" "${REST_US:-}" <<'EOF'
import re, sys
out, runs, rest_env = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def updates(path):
    # (serial CPU, clean, [(task CPU, body, dealt thread)]) per update, us
    res = []
    for line in open(path):
        x = line.split()
        tasks = [(float(x[4 + 3 * c]), int(x[5 + 3 * c]), int(x[6 + 3 * c])) for c in range(int(x[3]))]
        res.append((float(x[0]) + float(x[1]), x[2] == "1", tasks))
    return res
one = updates(f"{out}/u1.1.txt")
# the rest of a one-thread step: the --profile lines above the kernel's own, other than the terrain's, us a step
prof = open(f"{out}/t1.1.txt").read().split("inside the kernel step")[0]
rest = sum(float(m.group(2)) for m in re.finditer(r"^  (\S.*?)\s+[\d.]+ s\s+[\d.]+ %\s+([\d.]+) us a step", prof, re.M)
           if m.group(1).strip() != "terrain")
if rest_env:
    rest = float(rest_env)
n = 0
ser1 = s1 = ser2 = s2_total = s2_busy = 0.0
per_body1, per_body2 = {}, {}
for r in range(1, runs + 1):
    two = updates(f"{out}/u2.{r}.txt")
    for a, b in zip(one, two):
        if not b[1]:
            continue
        n += 1
        ser1 += a[0]
        s1 += sum(c for c, _, _ in a[2])
        ser2 += b[0]
        s2_total += sum(c for c, _, _ in b[2])
        threads = {}
        for c, _, q in b[2]:
            threads[q] = threads.get(q, 0) + c
        s2_busy += max(threads.values())
        for c, k, _ in a[2]:
            per_body1[k] = per_body1.get(k, 0) + c
        for c, k, _ in b[2]:
            per_body2[k] = per_body2.get(k, 0) + c
if n == 0:
    sys.exit("no update had both threads running its own tasks (the machine is too loaded)")
ser1, s1, ser2, s2_total, s2_busy = (x / n for x in (ser1, s1, ser2, s2_total, s2_busy))
print(f"over {n} clean updates of {len(one) * runs} (two-thread runs), CPU us an update:")
print(f"  1 thread:  serial {ser1:.1f} + tasks {s1:.1f} = soil {ser1 + s1:.1f}")
print(f"  2 threads: serial {ser2:.1f} + tasks {s2_total:.1f} in all ({100 * (s2_total / s1 - 1):+.1f} % work), "
      f"the busiest thread {s2_busy:.1f} ({100 * s2_busy / s2_total:.1f} %): soil {ser2 + s2_busy:.1f}")
print("  per body, 1 / 2 threads: " + ", ".join(f"{k}: {per_body1[k] / n:.1f} / {per_body2.get(k, 0) / n:.1f}" for k in sorted(per_body1)))
print(f"  rest of a step {rest:.1f} us ({'REST_US' if rest_env else 'the one-thread run --profile, wall'})")
print(f"  predicted speed-up of a step: {(rest + ser1 + s1) / (rest + ser2 + s2_busy):.3f} x "
      f"(soil alone {(ser1 + s1) / (ser2 + s2_busy):.3f} x)")
EOF
