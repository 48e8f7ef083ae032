#!/usr/bin/env python3
"""The live page in a real browser: `motive run --live 0` on the HMMWV double
lane change with the InteractiveDriver (on a 1 km square of flat ground,
as the keys' timing through a loaded headless browser is loose), opened by headless Chromium
(Selenium) at the printed URL, driven with the keyboard.

Checks: the page connects and draws (the 3-D canvas is not blank, frames
arrive, the status line shows the real-time factor); held keys (up, then
left) reach the CSV as throttle and left steering; V switches the camera;
the pause button holds the simulated time and resumes it; the stop button
ends the run with exit code 0; no console errors.

Usage: test_live_browser.py MOTIVE_CLI SOURCE_DIR WORK_DIR
Exits 77 (ctest: skipped) when Chromium, its driver or Selenium is absent.
"""
import csv
import os
import re
import subprocess
import sys
import threading
import time

import headless_browser

SKIP = 77


def main():
    cli, source, work = sys.argv[1:4]
    found = headless_browser.find()
    if isinstance(found, str):
        print("SKIP:", found)
        return SKIP
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "live_browser.csv")
    proc = subprocess.Popen([cli, "run", os.path.join(source, "configs", "scenarios", "hmmwv_dlc.yaml"),
                             "--data-root", os.path.join(source, "configs"), "--output", out,
                             "--set", "Duration [s]=300", "--set", "Driver Input File=drivers/InteractiveDriver.json",
                             "--set", "Terrain Input File=terrain/flat_1km.yaml",
                             "--live", "0"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    err = {"text": ""}

    def drain():
        for c in iter(lambda: proc.stderr.read(1), ""):
            err["text"] += c
    threading.Thread(target=drain, daemon=True).start()
    url = None
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None and not url:
        m = re.search(r"live view: (\S+)", err["text"])
        url = m.group(1) if m else None
        time.sleep(0.05)
    if not url:
        proc.kill()
        print(err["text"])
        print("FAIL: no URL printed")
        return 1

    browser = headless_browser.start(*found)
    failures = []
    js = browser.execute_script

    def wait(cond, seconds, what):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            if js("return " + cond):
                return True
            time.sleep(0.05)
        failures.append(what)
        return False

    def hold(key, seconds):
        ActionChains(browser).key_down(key).perform()
        time.sleep(seconds)
        ActionChains(browser).key_up(key).perform()

    try:
        browser.get(url)
        if not wait("!!(window.motiveLive && motiveLive.ready && motiveLive.frames > 10)", 150,
                    "the page did not connect and receive frames within 150 s"):
            raise RuntimeError
        status = browser.find_element(By.ID, "status").text
        print("status line:", status)
        if "real-time factor" not in status:
            failures.append("the status line shows no real-time factor: " + status)
        # the canvas: more than a handful of colours in its middle (the vehicle)
        colours = js("""
            const c = document.querySelector('#view canvas'), w = c.width, h = c.height;
            const k = document.createElement('canvas'); k.width = w; k.height = h;
            const g = k.getContext('2d'); g.drawImage(c, 0, 0);
            const d = g.getImageData(w / 4, h / 4, w / 2, h / 2).data, s = new Set();
            for (let i = 0; i < d.length; i += 4 * 7) s.add((d[i] >> 3) + ',' + (d[i + 1] >> 3) + ',' + (d[i + 2] >> 3));
            return s.size;""")
        print("distinct colours in the view's middle:", colours)
        if colours < 20:
            failures.append(f"the 3-D view looks blank ({colours} colours)")
        # drive: throttle held 1.2 s, then left held 0.4 s, then the brake
        browser.find_element(By.TAG_NAME, "body").click()
        hold(Keys.ARROW_UP, 1.2)
        hold(Keys.ARROW_LEFT, 0.4)
        hold(Keys.ARROW_DOWN, 1.5)  # and stop, wherever the loose timing has taken it
        print("one frame drawn in %.1f ms (software WebGL)" % js("return motiveLive.drawMs || 0"))
        # V: the next camera
        before = js("return document.getElementById('camera').value")
        ActionChains(browser).send_keys("v").perform()
        time.sleep(0.1)
        after = js("return document.getElementById('camera').value")
        print("camera:", before, "->", after)
        if before == after:
            failures.append("V did not switch the camera")
        # pause and resume with the button
        browser.find_element(By.ID, "pause").click()
        if wait("motiveLive.paused", 10, "the pause button did not pause"):
            t1 = js("return motiveLive.time")
            time.sleep(0.8)
            t2 = js("return motiveLive.time")
            print(f"paused: t {t1:.3f} -> {t2:.3f} s")
            if t2 != t1:
                failures.append("the time moved while paused")
            browser.find_element(By.ID, "pause").click()
            wait("!motiveLive.paused", 10, "the pause button did not resume")
        browser.find_element(By.ID, "stop").click()
        try:
            rc = proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            rc = None
        print("motive exit code after stop:", rc)
        if rc != 0:
            failures.append(f"the stop button did not end the run cleanly (exit {rc})")
        errors = [e for e in browser.get_log("browser") if e.get("level") == "SEVERE"]
        for e in errors:
            print("console error:", e.get("message"))
        if errors:
            failures.append(f"{len(errors)} console error(s)")
    except RuntimeError:
        pass
    finally:
        browser.quit()
        if proc.poll() is None:
            proc.kill()
    if proc.returncode == 0 and os.path.exists(out):
        with open(out) as f:
            rows = list(csv.DictReader(f))
        throttle = max(float(r["throttle"]) for r in rows)
        steering = max(float(r["steering"]) for r in rows)
        print(f"CSV: throttle up to {throttle:.3f}, steering up to {steering:.3f}")
        # 1.2 s of the up key at 2 1/s reaches full throttle; 0.4 s of left at 1.5 1/s about 0.6
        if throttle < 0.99:
            failures.append(f"the up key's throttle is not in the CSV (max {throttle})")
        if not 0.2 < steering <= 1.0:
            failures.append(f"the left key's steering is not in the CSV (max {steering})")
    for f in failures:
        print("FAIL:", f)
    if failures:
        print(err["text"][-2000:])
    print("PASS" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
