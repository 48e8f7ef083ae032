#!/usr/bin/env python3
"""The live page in a real browser: `motive run --live 0` on the HMMWV double
lane change with the InteractiveDriver (on a 1 km square of flat ground,
as the keys' timing through a loaded headless browser is loose), opened by headless Chromium
(Selenium) at the printed URL, driven with the keyboard.

Checks: the page connects and draws (the 3-D canvas is not blank, frames
arrive, the status line shows the real-time factor); held keys (up, then
left) reach the CSV as throttle and left steering; V switches the camera;
the pause button holds the simulated time and resumes it; a gamepad (a fake
one in the W3C "standard" mapping, installed before the page's scripts run:
headless Chromium has none): the right trigger reaches the CSV as throttle,
the left stick held left as left steering with the yaw rising (a left
turn), and unplugging it leaves the vehicle braking without throttle (the
dead man's switch); the stop button ends the run with exit code 0; no
console errors.  Then the HMMWV on the SCM soil: the page joining late
gets the deformed field, and after 1.5 s of the up key draws ruts (the
drawn grid sinks by more than 2 cm, more nodes than at rest); the reset
button takes them back (as many nodes sunk as at rest), without console
errors.

Usage: test_live_browser.py MOTIVE_CLI SOURCE_DIR WORK_DIR
Exits 77 (ctest: skipped) when Chromium, its driver or Selenium is absent.
"""
import csv
import os
import subprocess
import sys
import time

import headless_browser
import live_process

SKIP = 77


# A gamepad in the W3C Gamepad API's "standard" mapping (Gamepad, W3C Working
# Draft, "Remapping"): axes[0] the left stick's x (-1 left), buttons[6] / [7]
# the left / right triggers (value 0..1).  navigator.getGamepads() lists it
# once the test "plugs it in" (window.__padOn); the test moves its stick and
# triggers with execute_script.
FAKE_GAMEPAD = """
(() => {
  const buttons = Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 }));
  const pad = { id: 'Motive test pad (STANDARD GAMEPAD)', index: 0, connected: true, mapping: 'standard',
    axes: [0, 0, 0, 0], buttons, timestamp: 0 };
  window.__testPad = pad;
  window.__padOn = false;
  Object.defineProperty(navigator, 'getGamepads', { configurable: true,
    value: () => [window.__padOn ? pad : null, null, null, null] });
  window.__padEvent = (type) => {
    window.__padOn = type === 'gamepadconnected';
    const e = new Event(type);
    e.gamepad = pad;
    window.dispatchEvent(e);
  };
  window.__padSet = (stickX, rightTrigger, leftTrigger) => {
    pad.axes[0] = stickX;
    for (const [i, v] of [[7, rightTrigger], [6, leftTrigger]]) {
      pad.buttons[i].value = v;
      pad.buttons[i].pressed = v > 0.5;
    }
    pad.timestamp = performance.now();
  };
})();
"""


def drive_with_gamepad(js, wait, failures):
    """Plugs the fake pad in: the right trigger 1.5 s, then the stick held
    left 1 s (the trigger still held), then unplugged with the trigger held.
    Returns the page's times (s) at each phase's start and end."""
    if not wait("motiveLive.ready", 10, "the page is not ready for the gamepad"):
        return None
    w = {}
    js("__padEvent('gamepadconnected')")
    if not wait("motiveLive.pad !== null", 10, "the page did not take the gamepad"):
        return None
    w["throttle"] = [js("return motiveLive.time")]
    js("__padSet(0, 1, 0)")
    time.sleep(1.5)
    w["throttle"].append(js("return motiveLive.time"))
    w["left"] = [w["throttle"][1]]
    js("__padSet(-1, 1, 0)")
    time.sleep(1.0)
    js("__padSet(0, 1, 0)")
    w["left"].append(js("return motiveLive.time"))
    time.sleep(0.5)
    w["unplugged"] = [js("return motiveLive.time")]
    js("__padEvent('gamepaddisconnected')")  # the trigger still held when it goes
    time.sleep(1.5)
    w["unplugged"].append(js("return motiveLive.time"))
    note = js("return document.getElementById('note').textContent")
    print("gamepad phases (page time, s):", w, "note:", note)
    if "disconnected" not in note:
        failures.append("the page does not say the gamepad went: " + note)
    return w


def check_gamepad_rows(rows, w, failures):
    """The CSV over each gamepad phase: the right trigger's throttle, the
    stick's left steering and left turn (yaw rising), then on the unplug the
    dead man's switch (no throttle, full brake)."""
    def between(a, b):
        return [r for r in rows if a <= float(r["t"]) <= b]
    t0, t1 = w["throttle"]
    throttle = max((float(r["throttle"]) for r in between(t0, t1 + 0.3)), default=0)
    print(f"gamepad: throttle up to {throttle:.3f} under the right trigger")
    # the driver's throttle rate 2 1/s: full in 0.5 s of the 1.5 s held
    if throttle < 0.99:
        failures.append(f"the right trigger's throttle is not in the CSV (max {throttle})")
    l0, l1 = w["left"]
    left = between(l0, l1 + 0.5)
    steering = max((float(r["steering"]) for r in left), default=0)
    yaw = [float(r["yaw"]) for r in left]
    turned = yaw[-1] - yaw[0] if len(yaw) > 1 else 0
    print(f"gamepad: steering up to {steering:.3f} with the stick left; yaw {turned:+.4f} rad")
    # 1 s held at the driver's 1.5 1/s: full lock (less on a loose timing)
    if steering < 0.5:
        failures.append(f"the stick held left is not in the CSV's steering (max {steering})")
    if turned < 0.02:
        failures.append(f"the vehicle did not turn left with the stick (yaw {turned:+.4f} rad)")
    u0, u1 = w["unplugged"]
    before = between(u0 - 0.4, u0)
    after = between(u0 + 0.8, u1)
    print("gamepad: before the unplug throttle %s; after it throttle %s, braking %s" %
          ([r["throttle"] for r in before[-1:]], sorted({r["throttle"] for r in after}),
           sorted({r["braking"] for r in after})))
    if not before or float(before[-1]["throttle"]) < 0.99:
        failures.append("the trigger's throttle was not held up to the unplug")
    # braking and throttle reach their targets at the driver's rates within 0.8 s
    if not after or any(float(r["throttle"]) != 0.0 or float(r["braking"]) != 1.0 for r in after):
        failures.append("unplugging the gamepad did not leave the vehicle braking without throttle")


def soil_in_browser(browser_found, cli, source, work, failures):
    """The HMMWV on the SCM soil (configs/scenarios/hmmwv_scm.yaml) with the
    InteractiveDriver: the page joins after the wheels have sunk in, gets the
    deformed field, drives 1.5 s with the up key and draws the ruts (the
    drawn grid sinks by more than 2 cm), without console errors.  The heights
    themselves are checked against the soil's own output in test_live_soil.py."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    run = live_process.LiveRun([cli, "run", os.path.join(source, "configs", "scenarios", "hmmwv_scm.yaml"),
                                "--data-root", os.path.join(source, "configs"),
                                "--output", os.path.join(work, "live_soil_browser.csv"),
                                "--set", "Duration [s]=120", "--set", "Driver Input File=drivers/InteractiveDriver.json",
                                "--live", "0"], cwd=work)
    proc, url = run.proc, run.url
    if not url:
        failures.append("SCM: no URL printed")
        return
    browser = headless_browser.start(*browser_found)
    js = browser.execute_script
    try:
        browser.get(url)
        end = time.monotonic() + 150
        while time.monotonic() < end and not js("return !!(window.motiveLive && motiveLive.ready && "
                                                "motiveLive.frames > 10 && motiveLive.soilMessages > 0)"):
            time.sleep(0.1)
        joined = js("return motiveLive ? [motiveLive.soilMessages, motiveLive.soilNodes] : null")
        print("SCM: the page joined: soil messages, nodes:", joined)
        if not joined or joined[0] == 0:
            failures.append("SCM: the page got no soil message")
            return
        # grid nodes drawn sunk by more than 1 cm
        sunk = """
            let count = 0;
            for (let k = 0; ; ++k) {
              const z = motiveLive.terrainHeight(k);
              if (z === undefined || Number.isNaN(z)) break;
              if (z < -0.01) count++;
            }
            return count;"""
        while time.monotonic() < end and js("return motiveLive.time") < 2.0:
            time.sleep(0.1)  # the wheels settled in (dropped from the start's 0.7 m)
        at_rest = js(sunk)
        browser.find_element(By.TAG_NAME, "body").click()
        ActionChains(browser).key_down(Keys.ARROW_UP).perform()
        time.sleep(1.5)
        ActionChains(browser).key_up(Keys.ARROW_UP).perform()
        time.sleep(1.0)
        driven = js(sunk)
        got = js("""
            const t = motiveLive, n = t.soilNodes;
            let deepest = 0, count = 0;
            for (let k = 0; k < 400000; ++k) {
              const z = t.terrainHeight(k);
              if (z === undefined || Number.isNaN(z)) break;
              count++;
              deepest = Math.min(deepest, z);
            }
            return [t.soilMessages, n, count, deepest, t.time];""")
        print("SCM: soil messages %d, nodes %d; the drawn grid %d nodes, deepest %.4f m at t = %.2f s" % tuple(got))
        if got[1] < 20 or got[3] > -0.02:
            failures.append("SCM: the page does not draw the ruts (%d nodes, deepest %.4f m)" % (got[1], got[3]))
        # reset: the ruts go, the wheels sink in where they started as before
        browser.find_element(By.ID, "reset").click()
        wait_until = time.monotonic() + 30
        while time.monotonic() < wait_until and js("return motiveLive.time") > 1.5:
            time.sleep(0.1)  # until the reset's frames come (the time back near 0)
        time.sleep(2.0)  # the wheels settle as they did before the page joined
        after_reset = js(sunk)
        print("SCM: grid nodes drawn sunk > 1 cm: %d at rest, %d driven, %d after the reset" %
              (at_rest, driven, after_reset))
        if not (driven > at_rest and after_reset < driven and abs(after_reset - at_rest) <= 2):
            failures.append("SCM: the reset did not take the drawn ruts back to the start (%d, %d, %d)" %
                            (at_rest, driven, after_reset))
        browser.find_element(By.ID, "stop").click()
        try:
            rc = proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            rc = None
        if rc != 0:
            failures.append(f"SCM: the stop button did not end the run cleanly (exit {rc})")
        errors = [e for e in browser.get_log("browser") if e.get("level") == "SEVERE"]
        for e in errors:
            print("SCM console error:", e.get("message"))
        if errors:
            failures.append(f"SCM: {len(errors)} console error(s)")
    finally:
        browser.quit()
        if proc.poll() is None:
            proc.kill()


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
    run = live_process.LiveRun([cli, "run", os.path.join(source, "configs", "scenarios", "hmmwv_dlc.yaml"),
                                "--data-root", os.path.join(source, "configs"), "--output", out,
                                "--set", "Duration [s]=300", "--set", "Driver Input File=drivers/InteractiveDriver.json",
                                "--set", "Terrain Input File=terrain/flat_1km.yaml", "--live", "0"])
    proc, url, err = run.proc, run.url, run
    if not url:
        print(run.err)
        print("FAIL: no URL printed")
        return 1

    browser = headless_browser.start(*found)
    # a gamepad the page's scripts find: Chromium headless has none
    browser.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": FAKE_GAMEPAD})
    failures = []
    pad_windows = None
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
        pad_windows = drive_with_gamepad(js, wait, failures)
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
        if pad_windows:
            check_gamepad_rows(rows, pad_windows, failures)
    soil_in_browser(browser_found=found, cli=cli, source=source, work=work, failures=failures)
    for f in failures:
        print("FAIL:", f)
    if failures:
        print(err.err[-2000:])
    print("PASS" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
