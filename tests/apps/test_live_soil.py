#!/usr/bin/env python3
"""The SCM soil in the live view (`motive run --live`, issue 15), with Debian's
python3-websocket as the page's stand-in: the HMMWV on the 50 m SCM soil at
5 cm (configs/scenarios/hmmwv_scm.yaml, its own DataDriver), 3 s.

1. a client connected from the start gets soil messages (the documented
   layout: tag, count, node indices, float32 heights; at most 4096 nodes a
   message) between the frames; it resets the run at t = 2.5 s and stops it
   1 s into the new segment; applied to the scene's heights, its soil
   messages give at the end the soil's own sinkage output: the SCM's grid
   file (Output: Prefix -> out/hmmwv_scm_sinkage.csv, every stored node's
   sinkage, in double precision, written when the run ends), read here and
   interpolated bilinearly onto the scene's grid as SCMTerrain's height()
   does (Chrono::Vehicle SCMTerrain's GetHeight: the node levels, the
   undisturbed ones at the patch's z = 0).  The ruts of 1 to 2.5 s, undone
   by the reset, must have gone back to flat on the page;
2. a client that connects late (1.5 s in) gets the whole deformed field
   first, and ends with the same heights;
3. with h5py: the HDF5 output's soil snapshots (every 1 s) start again
   with the time in the new segment (0, 1, 2, then 0, 1).

usage: test_live_soil.py MOTIVE SOURCE_DIR WORK_DIR.  Exit 77 (skipped)
without the websocket module."""
import base64
import csv
import json
import math
import os
import struct
import sys
import threading
import time

try:
    import websocket  # python3-websocket (websocket-client)
except ImportError:
    print("skipped: no websocket module (Debian's python3-websocket)")
    sys.exit(77)

import live_process  # noqa: E402

MOTIVE, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
SCENARIO = os.path.join(SOURCE, "configs", "scenarios", "hmmwv_scm.yaml")
CONFIGS = os.path.join(SOURCE, "configs")
SOIL_TAG = 0x7FC05011
MAX_NODES = 4096
DURATION = 5.0
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def start():
    # the SCM writes its output files relative to the working folder
    cmd = [MOTIVE, "run", SCENARIO, "--data-root", CONFIGS, "--set", "Duration [s]=%g" % DURATION,
           "--output", os.path.join(WORK, "live_soil.h5"), "--csv", os.path.join(WORK, "live_soil.csv"),
           "--live", "0"]
    run = live_process.LiveRun(cmd, cwd=WORK)
    if run.url:
        return run.proc, run, run.host, run.token
    print(run.err)
    sys.exit("motive run --live printed no URL")


class Page:
    """What a page keeps: the scene's heights with the soil messages applied."""

    def __init__(self, base, token):
        self.ws = websocket.create_connection("ws://%s/ws?token=%s" % (base, token), timeout=30)
        self.scene = json.loads(self.ws.recv())
        t = self.scene["terrain"]
        self.nx, self.ny = t["nx"], t["ny"]
        raw = base64.b64decode(t["heights"])
        self.start = list(struct.unpack("<%df" % (len(raw) // 4), raw))
        self.heights = list(self.start)
        self.frames, self.soil_messages, self.soil_nodes, self.largest = 0, 0, 0, 0
        self.first_kinds = []  # the kinds of the first binary messages
        self.bad = []
        self.deepest_before_reset = {}
        self.last_time, self.segment = None, None
        self.segment_index = self.scene["header"] + 7 * len(self.scene["bodies"]) + \
            self.scene["channels"].index("segment")

    def read_all(self):
        """Every message until the run closes the connection."""
        while True:
            try:
                op, data = self.ws.recv_data()
            except (websocket.WebSocketConnectionClosedException, ConnectionError, OSError):
                return
            if op == websocket.ABNF.OPCODE_CLOSE:
                return
            if op != websocket.ABNF.OPCODE_BINARY:
                continue
            tag = struct.unpack_from("<I", data)[0]
            if tag == SOIL_TAG:
                n = struct.unpack_from("<I", data, 4)[0]
                if len(data) != 4 * (2 + 2 * n):
                    self.bad.append("a soil message of %d bytes for %d nodes" % (len(data), n))
                    continue
                nodes = struct.unpack_from("<%dI" % n, data, 8)
                values = struct.unpack_from("<%df" % n, data, 8 + 4 * n)
                for k, h in zip(nodes, values):
                    if k >= len(self.heights):
                        self.bad.append("node %d outside the grid" % k)
                        break
                    self.heights[k] = h
                    if self.segment == 0 and h < self.deepest_before_reset.get(k, 0.0):
                        self.deepest_before_reset[k] = h
                self.soil_messages += 1
                self.soil_nodes += n
                self.largest = max(self.largest, n)
                kind = "soil"
            else:
                f = struct.unpack("<%df" % (len(data) // 4), data)
                self.frames += 1
                self.last_time, self.segment = f[0], f[self.segment_index]
                kind = "frame"
            if len(self.first_kinds) < 8:
                self.first_kinds.append(kind)


def scm_heights(path, page):
    """The SCM's own grid file interpolated onto the scene's grid."""
    levels = {}
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        levels[(int(r["i"]), int(r["j"]))] = -float(r["sinkage [m]"])  # z0 = 0: the patch at the origin
    # the grid's frame from two nodes: x = x_min + i spacing
    a, b = rows[0], max(rows, key=lambda r: int(r["i"]))
    spacing = (float(b["x [m]"]) - float(a["x [m]"])) / (int(b["i"]) - int(a["i"]))
    x_min = float(a["x [m]"]) - int(a["i"]) * spacing
    y_min = float(a["y [m]"]) - int(a["j"]) * spacing
    t = page.scene["terrain"]
    out = {}
    for iy in range(page.ny):
        for ix in range(page.nx):
            k = iy * page.nx + ix
            if not math.isfinite(page.start[k]):
                continue
            u = (t["x0"] + ix * t["dx"] - x_min) / spacing
            v = (t["y0"] + iy * t["dy"] - y_min) / spacing
            i, j = math.floor(u), math.floor(v)
            fu, fv = u - i, v - j
            lv = lambda p, q: levels.get((p, q), 0.0)
            out[k] = ((1 - fu) * (1 - fv) * lv(i, j) + fu * (1 - fv) * lv(i + 1, j) + (1 - fu) * fv * lv(i, j + 1) +
                      fu * fv * lv(i + 1, j + 1))
    return out, spacing, len(rows)


def compare(page, expected, what):
    worst, where, sunk = 0.0, None, 0
    for k, h in expected.items():
        d = abs(page.heights[k] - h)
        if d > worst:
            worst, where = d, k
        if h < -0.01:
            sunk += 1
    # float32 heights of a few cm: 1e-8 m; the sinkage file's 9 digits
    check(worst < 1e-6 and sunk > 5,
          "%s: the drawn heights equal the SCM's sinkage output at the end (worst %.2e m at node %s; "
          "%d grid nodes sunk more than 1 cm)" % (what, worst, where, sunk))


proc, log, base, token = start()
late = None
try:
    early = Page(base, token)
    reader = threading.Thread(target=early.read_all, daemon=True)
    reader.start()
    # the second page joins once the vehicle has settled into the soil
    while early.last_time is None or early.last_time < 1.5:
        if proc.poll() is not None:
            break
        time.sleep(0.05)
    late = Page(base, token)
    late_reader = threading.Thread(target=late.read_all, daemon=True)
    late_reader.start()

    def wait_for(segment, t):
        while not (early.segment == segment and early.last_time >= t) and proc.poll() is None:
            time.sleep(0.02)
    wait_for(0, 2.5)
    early.ws.send(json.dumps({"type": "reset"}))
    wait_for(1, 1.0)
    early.ws.send(json.dumps({"type": "stop"}))
    rc = proc.wait(timeout=300)
    reader.join(timeout=10)
    late_reader.join(timeout=10)
except Exception:
    print(log.err[-3000:])
    raise
finally:
    if proc.poll() is None:
        proc.kill()
check(rc == 0, "the live run on the SCM soil, reset at 2.5 s, stops 1 s into its new segment (exit %s)" % rc)
print(log.err[-400:].strip())
for page, what in ((early, "the page from the start"), (late, "the page joining at t = 1.5 s")):
    check(not page.bad, "%s: every soil message well formed (%s)" % (what, page.bad[:3]))
    check(page.soil_messages > 0 and page.largest <= MAX_NODES,
          "%s: %d soil messages, %d nodes, at most %d a message (cap %d); %d frames" %
          (what, page.soil_messages, page.soil_nodes, page.largest, MAX_NODES, page.frames))
check(early.soil_messages > 5, "the page from the start gets the soil as it changes (%d messages)" % early.soil_messages)
check("soil" in late.first_kinds[:2],
      "the late page gets the deformed field at once (first messages: %s)" % late.first_kinds[:4])
sinkage = os.path.join(WORK, "out", "hmmwv_scm_sinkage.csv")
if os.path.exists(sinkage):
    expected, spacing, stored = scm_heights(sinkage, early)
    print("the SCM's grid file: %d stored nodes at %.3f m; the scene's grid %d x %d" %
          (stored, spacing, early.nx, early.ny))
    compare(early, expected, "the page from the start")
    compare(late, expected, "the page joining late")
    # what the reset undid: nodes deep in the rut on the page before the
    # reset (between 1 and 2.5 s of driving) and flat in the soil at the end
    undone = [k for k, h in expected.items() if h == 0.0 and early.deepest_before_reset.get(k, 0.0) < -0.01]
    check(len(undone) > 5, "the reset put %d grid nodes of the first segment's rut back to flat" % len(undone))
else:
    check(False, "the SCM wrote its sinkage file %s" % sinkage)

# the reset restored everything: the new segment's rows are the first
# segment's (the same DataDriver, the same start), bit for bit
with open(os.path.join(WORK, "live_soil.csv")) as f:
    rows = list(csv.DictReader(f))
seg = {0: {}, 1: {}}
for r in rows:
    seg[int(float(r["segment"]))][r["t"]] = {k: v for k, v in r.items() if k != "segment"}
common = sorted(set(seg[0]) & set(seg[1]), key=float)
same = [t for t in common if seg[0][t] == seg[1][t]]
check(len(common) > 40 and len(same) == len(common),
      "after the reset the run repeats itself: %d of the %d rows of both segments equal to the last digit "
      "(the soil restored too)" % (len(same), len(common)))

try:
    import h5py
except ImportError:
    h5py = None
if h5py:
    with h5py.File(os.path.join(WORK, "live_soil.h5"), "r") as f:
        times = [round(float(t), 3) for t in f["soil/time"][:]]
        segments = [float(f["channels/segment"][int(r)]) for r in f["soil/row"][:]]
    check(times == [0.0, 1.0, 2.0, 0.0, 1.0] and segments == [0, 0, 0, 1, 1],
          "the HDF5 soil snapshots start again with the new segment (times %s, segments %s)" % (times, segments))
else:
    print("skip the HDF5 check: no h5py")

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
