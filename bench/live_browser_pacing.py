#!/usr/bin/env python3
"""Issue 15's benchmark: the live run holds real time with the browser
attached.  Runs the HMMWV double lane change (configs/scenarios/hmmwv_dlc.yaml,
its PathFollower, D s, default 60, on the 1 km flat patch starting at
x = -480 m) with `--live 0`, opens the printed URL in
headless Chromium (tests/apps/headless_browser.py: Debian's chromium and
chromium-driver through python3-selenium, software WebGL) and reports:

  run pacing    simulated time over wall time from the URL's printing to the
                end of the loop (`live view: N frames;` on stderr): 1.000 is
                real time, the issue asks within 1 %;
  page pacing   the page's own clock (motiveLive.time, the simulated time of
                the last frame it drew) against wall time, sampled every
                second: the slope of a least-squares line through the samples
                over the whole run, and the largest lag of the page behind
                the run's real-time schedule;
  frames        frames the page received (motiveLive.frames) and their rate.

Timings on a shared machine are noisy; the page is software-rendered (a GPU
browser draws faster).

usage: bench/live_browser_pacing.py [D]   (from the source folder, after building motive)"""
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "apps"))
import headless_browser  # noqa: E402
import live_process  # noqa: E402

D = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0


def main():
    found = headless_browser.find()
    if isinstance(found, str):
        print("cannot run:", found)
        return 1
    work = tempfile.mkdtemp()
    cmd = [os.path.abspath("build/release/bin/motive"), "run", os.path.abspath("configs/scenarios/hmmwv_dlc.yaml"),
           "--data-root", os.path.abspath("configs"), "--set", "Duration [s]=%g" % D,
           # 700 m of driving in 60 s: the 1 km patch, the start moved back
           # so that the lane change comes after 360 m of straight
           "--set", "Terrain Input File=terrain/flat_1km.yaml", "--set", "Initial Location [m]=[-480, 0, 0.7]",
           "--output", os.path.join(work, "live.csv"), "--live", "0"]
    run = live_process.LiveRun(cmd, cwd=work)
    if not run.url:
        print(run.err[-2000:])
        print("the run printed no URL")
        return 1
    p, started, url = run.proc, run.url_seen, run.url
    browser = headless_browser.start(*found)
    samples = []  # (wall s since the URL, the page's simulated time)
    try:
        browser.get(url)
        while p.poll() is None and run.loop_ended is None:
            t = browser.execute_script("return window.motiveLive ? [motiveLive.ready, motiveLive.time, "
                                       "motiveLive.frames] : null")
            if t and t[0]:
                samples.append((time.monotonic() - started, t[1], t[2]))
            time.sleep(1.0)
    finally:
        browser.quit()
    p.wait(timeout=60)
    if run.loop_ended is None:
        print(run.err[-2000:])
        print("the run did not report its end")
        return 1
    wall = run.loop_ended - started
    print(f"{D:g} s of the DLC with --live and headless Chromium attached:")
    print(f"  run pacing: {D:.1f} s simulated in {wall:.2f} s wall: {D / wall:.4f} (issue: within 1 % of 1)")
    pts = [(w, s) for w, s, _ in samples if s > 0]
    if len(pts) >= 3:
        n = len(pts)
        mw = sum(w for w, _ in pts) / n
        ms = sum(s for _, s in pts) / n
        slope = sum((w - mw) * (s - ms) for w, s in pts) / sum((w - mw) ** 2 for w, _ in pts)
        lag = max(w - s for w, s in pts) - min(w - s for w, s in pts)
        frames = samples[-1][2] - samples[0][2]
        span = samples[-1][0] - samples[0][0]
        print(f"  page pacing: slope {slope:.4f} simulated s a wall s over {n} samples; the page's lag behind "
              f"real time varies by {lag:.3f} s; {frames} frames received in {span:.1f} s "
              f"({frames / span:.1f} a second)")
    last = run.err[run.err.rfind("live view: "):].splitlines()[0]
    print("  motive: " + last)
    return 0


if __name__ == "__main__":
    sys.exit(main())
