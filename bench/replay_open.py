#!/usr/bin/env python3
"""How long a replay page takes to open and how fast it plays, in headless
Chromium (software WebGL, SwiftShader): for N fresh browsers, the time from
the navigation to the first frame drawn (with the page's own marks: script
start, three.js imported, scene built), the frames a second of a 3 s
playback at 1x and what one frame costs the page.  A desktop browser with a
GPU opens and draws faster; the machine's load moves these figures a lot:
repeat.
  /usr/bin/python3 bench/replay_open.py PAGE.html [N]
(make the page with `motive run configs/scenarios/hmmwv_dlc.yaml --data-root
configs --replay PAGE.html`)
"""
import os
import statistics
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service


def once(page):
    o = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--window-size=1200,900",
              "--use-angle=swiftshader", "--enable-unsafe-swiftshader"):
        o.add_argument(a)
    b = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
    try:
        b.get("about:blank")
        b.get("file://" + os.path.abspath(page))
        while not b.execute_script("return !!(window.motiveReplay && window.motiveReplay.ready)"):
            time.sleep(0.01)
        m = b.execute_script("return motiveReplay.marks")
        # a playback that stops itself (a page busy drawing holds every
        # script call), the frames the compositor presented over its time
        b.execute_script("motiveReplay.seek(1); motiveReplay.playFor(1, 3000)")
        time.sleep(3)
        played = b.execute_script("return motiveReplay.played()")
        while played["playing"]:
            time.sleep(0.2)
            played = b.execute_script("return motiveReplay.played()")
        fps = round(1000 * played["frames"] / max(played["ms"], 1), 1)
        cost = b.execute_script("""
            const R = motiveReplay, gl = R.three.renderer.getContext(), t = performance.now();
            for (let i = 0; i < 10; ++i) { R.seek(2 + 0.37 * i); gl.finish(); }
            return (performance.now() - t) / 10;""")
        return m, fps, cost
    finally:
        b.quit()


def main():
    page, n = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 3
    print(f"{page}: {os.path.getsize(page) / 1e6:.2f} MB")
    opened, rates = [], []
    for i in range(n):
        m, fps, cost = once(page)
        opened.append(m["drawn"] / 1000), rates.append(fps)
        print(f"run {i + 1}: first frame {m['drawn'] / 1000:.2f} s after the navigation (script start "
              f"{m['start'] / 1000:.2f} s, three.js imported {m['imported'] / 1000:.2f} s, scene built "
              f"{m['built'] / 1000:.2f} s); playback {fps} frames a second; one frame {cost:.1f} ms")
    print(f"median: opens in {statistics.median(opened):.2f} s, plays at {statistics.median(rates)} frames a second")


if __name__ == "__main__":
    main()
