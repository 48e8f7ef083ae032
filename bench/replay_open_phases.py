#!/usr/bin/env python3
"""Where a replay page's opening time goes, phase by phase, for one or more
pages loaded in turn in ONE warm headless Chromium (software WebGL,
SwiftShader): medians over N loads of the page's marks (window.motiveReplay
.marks, ms): "start" (navigation to the viewer's script: the HTML parse and
uPlot), "import" (three.js imported from its blob URL), "renderer" (WebGL
context and three's WebGLRenderer), "scene" (bodies, terrain, tire arrows),
"draw" (the first render: shader compilation).  A warm browser leaves out
the GPU process's and SwiftShader's start-up (0.7-2 s on a loaded machine),
which bench/replay_open.py's fresh browsers include.  The machine's load
moves these figures a lot: interleave the pages, repeat, and say `uptime`.
  /usr/bin/python3 bench/replay_open_phases.py PAGE.html [PAGE2.html ...]  (N=6 loads each; REPS=N)
"""
import os
import statistics as st
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service


def main():
    pages = [os.path.abspath(p) for p in sys.argv[1:]]
    o = webdriver.ChromeOptions()
    o.binary_location = "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--window-size=1200,900",
              "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--allow-file-access-from-files"):
        o.add_argument(a)
    b = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
    marks = {p: [] for p in pages}
    try:
        b.get("file://" + pages[0])  # warm-up: the GPU process and SwiftShader start
        time.sleep(2)
        for _ in range(int(os.environ.get("REPS", "6"))):
            for p in pages:
                b.get("file://" + p)
                t = time.monotonic()
                while time.monotonic() - t < 30 and not b.execute_script(
                        "return !!(window.motiveReplay && window.motiveReplay.ready)"):
                    time.sleep(0.02)
                time.sleep(0.3)
                marks[p].append(b.execute_script("return motiveReplay.marks"))
    finally:
        b.quit()
    print(os.popen("uptime").read().strip())
    for p in pages:
        m = marks[p]

        def phase(a, c):
            return st.median([x[c] - x[a] for x in m])
        print(f"{os.path.basename(p)}: n={len(m)} start {st.median([x['start'] for x in m]):.0f}, "
              f"import {phase('start', 'imported'):.0f}, renderer {phase('imported', 'renderer'):.0f}, "
              f"scene {phase('renderer', 'built'):.0f}, draw {phase('built', 'drawn'):.0f}; "
              f"script start to first frame {phase('start', 'drawn'):.0f}, "
              f"navigation to first frame {st.median([x['drawn'] for x in m]):.0f} ms (medians)")


if __name__ == "__main__":
    main()
