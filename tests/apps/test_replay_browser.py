#!/usr/bin/env python3
"""The replay page in a real browser: `motive run --replay` on the HMMWV
double lane change (12 s), opened from disk by headless Chromium (Selenium).

Checks: no console errors; the 3-D canvas is not blank and shows something
other than the sky and the ground where the vehicle is (the middle of the
chase camera's view); moving the slider to t = 10 s moves the vehicle (with
the camera held still, the image changes where the vehicle was) and the
plots' cursor; the frame rate of a headless playback is reported.  Then the
M113's replay (configs/scenarios/m113_accel.yaml, 1 s): it opens without
console errors, each sprocket gear draws as its tooth-profile mesh, and a
camera beside the left gear sees its faces (the part colour, orange).

Usage: test_replay_browser.py MOTIVE_CLI SOURCE_DIR WORK_DIR
Exits 77 (ctest: skipped) when Chromium, its driver or Selenium is absent.
"""
import os
import subprocess
import sys
import time

import headless_browser

SKIP = 77


def main():
    cli, source, work = sys.argv[1:4]
    found = headless_browser.find()
    if isinstance(found, str):
        print("SKIP:", found)
        return SKIP

    os.makedirs(work, exist_ok=True)
    page = os.path.join(work, "dlc_replay.html")
    run = subprocess.run([cli, "run", os.path.join(source, "configs/scenarios/hmmwv_dlc.yaml"), "--data-root",
                          os.path.join(source, "configs"), "--output", os.path.join(work, "dlc_replay.csv"),
                          "--set", "Duration [s]=12", "--replay", page], capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stdout, run.stderr)
        print("FAIL: motive run --replay exited with", run.returncode)
        return 1

    m113 = os.path.join(work, "m113_replay.html")
    run = subprocess.run([cli, "run", os.path.join(source, "configs/scenarios/m113_accel.yaml"), "--data-root",
                          os.path.join(source, "configs"), "--output", os.path.join(work, "m113_replay.csv"),
                          "--set", "Duration [s]=1", "--replay", m113], capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stdout, run.stderr)
        print("FAIL: motive run --replay of the M113 exited with", run.returncode)
        return 1

    browser = headless_browser.start(*found, extra=("--allow-file-access-from-files",))
    failures = []
    try:
        start = time.monotonic()
        browser.get("file://" + os.path.abspath(page))
        while time.monotonic() - start < 30:
            if browser.execute_script("return !!(window.motiveReplay && window.motiveReplay.ready)"):
                break
            time.sleep(0.02)
        opened = time.monotonic() - start
        first = browser.execute_script("return window.motiveReplay ? motiveReplay.openedMs : null")
        print(f"page opened, first frame drawn {first / 1000 if first else float('nan'):.2f} s after the navigation "
              f"started ({opened:.2f} s as the test saw it; headless, software WebGL)")
        marks = browser.execute_script("return window.motiveReplay ? motiveReplay.marks : null") or {}
        print("  marks, ms after the navigation's start: " +
              ", ".join(f"{k} {v:.0f}" for k, v in sorted(marks.items(), key=lambda kv: kv[1])))
        if not browser.execute_script("return !!(window.motiveReplay && window.motiveReplay.ready)"):
            failures.append("the replay did not become ready within 30 s")
            raise RuntimeError

        # the canvas's pixels in a region, as [r, g, b] rows (a 2-D copy of
        # the WebGL canvas, read by the test, not by the viewer); drawn again
        # in the same task, as the viewer does not preserve its drawing buffer
        def pixels(x0, y0, w, h):
            return browser.execute_script("""
                motiveReplay.render();
                const c = document.querySelector('#view canvas');
                const k = document.createElement('canvas');
                k.width = c.width; k.height = c.height;
                const g = k.getContext('2d');
                g.drawImage(c, 0, 0);
                const sx = c.width / c.clientWidth;
                const d = g.getImageData(Math.round(arguments[0] * c.width), Math.round(arguments[1] * c.height),
                                         Math.max(1, Math.round(arguments[2] * c.width)),
                                         Math.max(1, Math.round(arguments[3] * c.height))).data;
                const out = [];
                for (let i = 0; i < d.length; i += 4) out.push([d[i], d[i + 1], d[i + 2]]);
                return out;""", x0, y0, w, h)

        def distinct(px):
            return len({tuple(p) for p in px})

        def differing(a, b, tol=30):
            return sum(1 for p, q in zip(a, b) if max(abs(p[i] - q[i]) for i in range(3)) > tol) / max(1, len(a))

        sky = (0xcf, 0xe3, 0xf2)  # the viewer's background
        whole = pixels(0, 0, 1, 1)
        if distinct(whole) < 50:
            failures.append(f"the canvas is (nearly) blank: {distinct(whole)} distinct colours")
        # chase camera at t = 0: the vehicle sits in the middle of the view
        middle = pixels(0.4, 0.35, 0.2, 0.3)
        non_sky = sum(1 for p in middle if max(abs(p[i] - sky[i]) for i in range(3)) > 25) / len(middle)
        dark_or_blue = sum(1 for p in middle if p[0] < 90 or (p[2] > p[0] + 25)) / len(middle)
        print(f"middle of the chase view: {non_sky:.0%} not sky, {dark_or_blue:.0%} tire-dark or chassis-blue")
        if dark_or_blue < 0.05:
            failures.append("the middle of the chase view shows no vehicle (no tire-dark or chassis-blue pixels)")

        # the plots come just after the first frame
        waited = time.monotonic()
        while time.monotonic() - waited < 20 and not browser.execute_script("return motiveReplay.plotted"):
            time.sleep(0.02)
        if not browser.execute_script("return motiveReplay.plotted"):
            failures.append("the plots were not built within 20 s of the first frame")

        # a camera held still: the vehicle leaves the place it had at t = 0
        browser.execute_script("motiveReplay.setCamera('orbit', true); motiveReplay.seek(0);")
        time.sleep(0.2)
        browser.execute_script("motiveReplay.setCamera('orbit', false); motiveReplay.seek(0);")
        time.sleep(0.2)
        before = pixels(0.4, 0.3, 0.2, 0.4)
        cursor0 = browser.execute_script("return motiveReplay.cursorLeft(0)")
        slider = browser.find_element("id", "slider")
        # the slider as a user moves it: set its value, fire its input event
        browser.execute_script("arguments[0].value = 10; arguments[0].dispatchEvent(new Event('input'));", slider)
        waited = time.monotonic()
        while time.monotonic() - waited < 20 and browser.execute_script("return motiveReplay.shown()") != 10:
            time.sleep(0.05)
        t = browser.execute_script("return motiveReplay.time()")
        after = pixels(0.4, 0.3, 0.2, 0.4)
        cursor10 = browser.execute_script("return motiveReplay.cursorLeft(0)")
        changed = differing(before, after)
        print(f"slider to t = {t:.2f} s: {changed:.0%} of the vehicle's region changed; "
              f"plot cursor {cursor0} -> {cursor10} px")
        if abs(t - 10) > 1e-3:
            failures.append(f"the slider set t = {t}, not 10 s")
        if changed < 0.05:
            failures.append("moving to t = 10 s did not change the image where the vehicle was")
        if cursor0 is None or cursor10 is None or not cursor10 > cursor0 + 50:
            failures.append(f"the plot cursor did not move right: {cursor0} -> {cursor10}")

        # headless playback at 1x for 2 s, chase camera: frames a second. The
        # page stops the playback itself, so a loaded machine that draws slowly
        # only delays the answer, never leaves the script waiting on a page
        # that is still busy drawing
        browser.execute_script("motiveReplay.setCamera('chase', true); motiveReplay.seek(1); "
                               "motiveReplay.playFor(1, 2000);")
        time.sleep(2.0)
        waited = time.monotonic()
        played = browser.execute_script("return motiveReplay.played()")
        while played["playing"] and time.monotonic() - waited < 60:
            time.sleep(0.2)
            played = browser.execute_script("return motiveReplay.played()")
        fps = played["frames"] / max(played["ms"], 1.0) * 1000.0
        # what one frame costs the page (pose, camera, render, plot cursors),
        # waiting for the GL commands to finish: the rate it could draw at
        cost = browser.execute_script("""
            const R = motiveReplay, gl = R.three.renderer.getContext();
            const t = performance.now();
            for (let i = 0; i < 10; ++i) { R.seek(2 + 0.37 * i); gl.finish(); }
            return (performance.now() - t) / 10;""")
        print(f"headless playback: {fps:.1f} frames a second ({played['frames']} in {played['ms']:.0f} ms); "
              f"one frame costs {cost:.1f} ms "
              f"({1000 / cost:.0f} frames a second at most; software rendering, a GPU browser is faster)")
        if not fps or fps < 1:
            failures.append("the playback drew no frames")

        errors = [e for e in browser.get_log("browser") if e.get("level") == "SEVERE"]
        for e in errors:
            print("console error:", e.get("message"))
        if errors:
            failures.append(f"{len(errors)} console error(s)")

        # the M113: its gears as meshes, seen from beside the left one
        start = time.monotonic()
        browser.get("file://" + os.path.abspath(m113))
        while time.monotonic() - start < 30:
            if browser.execute_script("return !!(window.motiveReplay && window.motiveReplay.ready)"):
                break
            time.sleep(0.02)
        if not browser.execute_script("return !!(window.motiveReplay && window.motiveReplay.ready)"):
            failures.append("the M113 replay did not become ready within 30 s")
            raise RuntimeError
        gears = browser.execute_script("""
            const out = [];
            motiveReplay.three.scene.traverse((o) => {
              if (o.isGroup && o.name.endsWith('_gear') && o.name.includes('Sprocket'))
                out.push(o.children.map((m) => m.geometry.index ? m.geometry.index.count / 3 : 0));
            });
            return out;""")
        print(f"M113 gears: {gears} triangles")
        if len(gears) != 2 or any(len(g) != 1 or g[0] < 500 for g in gears):
            failures.append(f"the M113's two gears are not drawn as one tooth-profile mesh each: {gears}")
        # a camera between the tracks looking at the left gear (its body's
        # pose at t = 0: the gear's centre 1.08 m left of the chassis frame)
        part = browser.execute_script("""
            const R = motiveReplay, T = R.three.THREE;
            let gear = null;
            R.three.scene.traverse((o) => { if (o.isGroup && o.name.includes('Sprocket Left') && o.name.endsWith('_gear')) gear = o; });
            R.seek(0);
            const c = gear.position;
            R.three.camera.position.set(c.x + 0.4, c.y - 0.8, c.z + 0.1);
            R.three.camera.lookAt(c);
            R.three.renderer.render(R.three.scene, R.three.camera);
            const src = R.three.renderer.domElement;
            const k = document.createElement('canvas');
            k.width = src.width; k.height = src.height;
            const g = k.getContext('2d');
            g.drawImage(src, 0, 0);
            const d = g.getImageData(Math.round(0.35 * src.width), Math.round(0.25 * src.height),
                                     Math.round(0.3 * src.width), Math.round(0.5 * src.height)).data;
            let n = 0;
            for (let i = 0; i < d.length; i += 4) n += d[i] > d[i + 2] + 40 && d[i] > 60;
            return n / (d.length / 4);""")
        print(f"beside the left gear: {part:.0%} of the middle in the part colour")
        if part < 0.1:
            failures.append("a camera beside the M113's left gear does not see its faces")
        errors = [e for e in browser.get_log("browser") if e.get("level") == "SEVERE"]
        for e in errors:
            print("console error (M113):", e.get("message"))
        if errors:
            failures.append(f"{len(errors)} console error(s) on the M113's replay")
    except RuntimeError:
        pass
    finally:
        browser.quit()
    for f in failures:
        print("FAIL:", f)
    print("PASS" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
