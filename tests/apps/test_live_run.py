#!/usr/bin/env python3
"""End-to-end check of `motive run --live` (issue 15), with Debian's
python3-websocket as the page's stand-in:

1. the HMMWV DLC scenario with the InteractiveDriver and --live 0: the URL
   (ephemeral port, token) is printed at the start; the page and the
   WebSocket are refused without the token (and with a wrong one); with it,
   the scene comes first, then binary frames of the documented size; the
   operator's throttle and steering reach the CSV through the driver's rate
   limits (the ramp's slope is the file's "Steering Rate [1/s]"); a second
   connection sending an out-of-range value is closed (1008, with the reason,
   logged) while the run goes on; pause holds the time, resume goes on, reset
   puts the chassis back where it started and starts segment 1 (the CSV's
   last column with --live; the time 0 again, rising within each segment);
   a "stop" message ends the run, exit 0;
2. the same scenario, 1 s, nobody connected: it ends at its duration, exit 0,
   the driver holding zero throttle and full brake all along;
3. the scenario with its own PathFollower, 1 s: the state hash over every
   step is the same with --live as without (watching changes nothing);
4. with Chrono's data, Audi's manual gearbox: the gear the page asks for
   (2, after 1 s in first) is the CSV's gear.

usage: test_live_run.py MOTIVE SOURCE_DIR WORK_DIR.  Exit 77 (skipped) without
the websocket module."""
import csv
import json
import os
import re
import select
import struct
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

try:
    import websocket  # python3-websocket (websocket-client)
except ImportError:
    print("skipped: no websocket module (Debian's python3-websocket)")
    sys.exit(77)

import live_process  # noqa: E402

MOTIVE, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
SCENARIO = os.path.join(SOURCE, "configs", "scenarios", "hmmwv_dlc.yaml")
CONFIGS = os.path.join(SOURCE, "configs")
STEERING_RATE = 1.5  # configs/drivers/InteractiveDriver.json
CENTRING_RATE = 3.0
THROTTLE_RATE = 2.0
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def start(duration, csv_path):
    cmd = [MOTIVE, "run", SCENARIO, "--data-root", CONFIGS, "--set", "Duration [s]=%g" % duration,
           "--set", "Driver Input File=drivers/InteractiveDriver.json",
           "--set", "Terrain Input File=terrain/flat_1km.yaml", "--output", csv_path, "--live", "0"]
    run = live_process.LiveRun(cmd)
    if run.url:
        return run.proc, run, run.url, run.port, run.token
    print(run.err)
    sys.exit("motive run --live printed no URL")


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def refused(url):
    try:
        websocket.create_connection(url, timeout=5).close()
        return None
    except websocket.WebSocketBadStatusException as e:
        return e.status_code


def http_status(url):
    try:
        with urllib.request.urlopen(url, timeout=5) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as e:
        return e.code, ""


# ---- 1. an operator drives, then stops the run --------------------------------
csv1 = os.path.join(WORK, "live_drive.csv")
proc, log, url, port, token = start(60, csv1)
try:
    base = "127.0.0.1:%d" % port
    check(http_status("http://%s/" % base)[0] == 403, "the page without the token: 403")
    status, page = http_status(url)
    check(status == 200 and "Motive live" in page and "motiveScene" in page, "the page with the token: 200")
    check(refused("ws://%s/ws" % base) == 403, "a WebSocket without the token is refused (403)")
    check(refused("ws://%s/ws?token=%s" % (base, "0" * len(token))) == 403, "a WebSocket with a wrong token is refused")

    ws = websocket.create_connection("ws://%s/ws?token=%s" % (base, token), timeout=10)
    scene = json.loads(ws.recv())
    check(scene["type"] == "scene" and "steering" in scene["channels"] and len(scene["bodies"]) > 5,
          "the scene comes first (%d bodies, %d channels)" % (len(scene["bodies"]), len(scene["channels"])))
    header, nb, nc = scene["header"], len(scene["bodies"]), len(scene["channels"])

    def frame():
        while True:
            op, data = ws.recv_data()
            if op == websocket.ABNF.OPCODE_BINARY:
                return struct.unpack("<%df" % (len(data) // 4), data)

    def latest():
        # the newest frame: those already buffered (the socket readable
        # at once) are read and dropped
        f = frame()
        while select.select([ws.sock], [], [], 0)[0]:
            f = frame()
        return f

    f = frame()
    first_x = f[header]  # the first body's x (m): the chassis, first in system order
    check(len(f) == header + 7 * nb + nc, "a frame holds the header, 7 floats a body and the channels")
    # drive: 60 % left, 80 % throttle, no brake, for 1 s of simulated time;
    # then straight on, coasting with a touch of brake
    t_start = f[0]
    command = json.dumps({"type": "input", "steering": 0.6, "throttle": 0.8, "braking": 0.0})
    last = t_start
    while last < t_start + 1.0:
        ws.send(command)
        last = frame()[0]
    command = json.dumps({"type": "input", "steering": 0.0, "throttle": 0.0, "braking": 0.2})
    ws.send(command)
    # the command holds 0.5 s of wall time: a client that stops sending
    # leaves the vehicle braking (the frames' braking channel)
    braking = header + 7 * nb + scene["channels"].index("braking")
    time.sleep(1.0)
    check(latest()[braking] == 1.0, "no command for 1 s: full brake (%.3f)" % latest()[braking])
    ws.send(command)
    time.sleep(0.3)
    check(abs(latest()[braking] - 0.2) < 1e-6, "commands again: the brake at 20 %% again (%.3f)" % latest()[braking])
    # a hostile second client: out of range; it is closed, the run goes on
    bad = websocket.create_connection("ws://%s/ws?token=%s" % (base, token), timeout=10)
    bad.send(json.dumps({"type": "input", "steering": 5, "throttle": 0, "braking": 0}))
    code, reason = None, ""
    for _ in range(1000):
        op, data = bad.recv_data(control_frame=True)
        if op == websocket.ABNF.OPCODE_CLOSE:
            code = struct.unpack(">H", data[:2])[0] if len(data) >= 2 else None
            reason = data[2:].decode(errors="replace")
            break
    check(code == 1008 and "steering" in reason, "a bad message closes its connection: %s %r" % (code, reason))
    bad.close()
    # an oversized one (2 kB): closed by the WebSocket layer, 1009 (too big)
    big = websocket.create_connection("ws://%s/ws?token=%s" % (base, token), timeout=10)
    big.send(json.dumps({"type": "pause", "pad": "x" * 2000}))
    code = None
    try:
        for _ in range(1000):
            op, data = big.recv_data(control_frame=True)
            if op == websocket.ABNF.OPCODE_CLOSE:
                code = struct.unpack(">H", data[:2])[0] if len(data) >= 2 else None
                break
    except websocket.WebSocketConnectionClosedException:
        code = "closed"
    check(code in (1009, "closed"), "an oversized message closes its connection (%s)" % code)
    big.close()
    t_before = frame()[0]
    ws.send(command)
    time.sleep(0.5)
    t_after = latest()[0]
    check(t_after > t_before, "the run goes on after the bad client (t %.2f -> %.2f s)" % (t_before, t_after))
    check(proc.poll() is None, "motive still runs")
    # pause: the time holds (frames still come, flagged paused); resume: it goes on
    ws.send(json.dumps({"type": "pause"}))
    time.sleep(0.3)
    f1 = latest()
    time.sleep(0.6)
    f2 = latest()
    check(f1[2] == 1.0 and f2[2] == 1.0 and f2[0] == f1[0], "paused: the time holds at %.3f s" % f2[0])
    ws.send(json.dumps({"type": "resume"}))
    time.sleep(0.5)
    f3 = latest()
    check(f3[2] == 0.0 and f3[0] > f2[0] + 0.2, "resumed: the time goes on (%.3f s)" % f3[0])
    # reset: back to the state at the start (the chassis where it started)
    x0 = latest()[header + 0]
    ws.send(json.dumps({"type": "reset"}))
    f4 = None
    for _ in range(200):
        f4 = frame()
        if f4[0] < 0.2:
            break
    check(f4 is not None and f4[0] < 0.2, "reset: the time starts again (%.3f s)" % f4[0])
    segment = header + 7 * nb + scene["channels"].index("segment")
    check(f4[segment] == 1.0, "reset: the frames' segment channel is 1 (%.1f)" % f4[segment])
    check(abs(f4[header] - first_x) < 0.05 and abs(x0 - first_x) > 1,
          "reset: the chassis is back at x = %.3f m (from %.3f m)" % (f4[header], x0))
    ws.send(json.dumps({"type": "stop"}))
    try:
        rc = proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        rc = None
    check(rc == 0, "a stop message ends the run cleanly (exit %s)" % rc)
    ws.close()
except Exception:
    print(log.err[-3000:])
    raise
finally:
    if proc.poll() is None:
        proc.kill()
time.sleep(0.2)
err = log.err
check("closing the connection of" in err and "\"steering\" must be in [-1, 1], got 5" in err,
      "the reason is logged")
check("WebSocket refused" in err and "token" in err, "the refused WebSocket is logged")
check("message longer than 512 bytes" in err, "the oversized message is logged")

rows = read_csv(csv1)
check(rows[-1]["t"] < 1, "the CSV ends where the run stopped, after the reset (t = %.2f s)" % rows[-1]["t"])
# the reset starts a new segment: the CSV's last column counts them (0 from
# the start), the time is the simulation's, starting again at 0 in each
# segment and rising within it
with open(csv1) as f:
    check(f.readline().strip().split(",")[-1] == "segment", "with --live the CSV's last column is the segment")
segments = [r["segment"] for r in rows]
back = [k for k in range(1, len(rows)) if rows[k]["t"] < rows[k - 1]["t"]]
check(len(back) == 1 and segments[:back[0]] == [0.0] * back[0] and set(segments[back[0]:]) == {1.0},
      "segment 0 up to the reset, 1 after it (the time goes back once, at row %s)" % back)
check(bool(back) and rows[back[0]]["t"] == 0.0 and rows[back[0] - 1]["t"] > 1,
      "the new segment starts at t = 0 (the last of segment 0 at t = %.2f s)" % (rows[back[0] - 1]["t"] if back else -1))
check(all(b["t"] > a["t"] for a, b in zip(rows, rows[1:]) if a["segment"] == b["segment"]),
      "within a segment the time rises")
check(abs(max(r["steering"] for r in rows) - 0.6) < 1e-9, "the CSV records the 60 % left asked for")
check(abs(max(r["throttle"] for r in rows) - 0.8) < 1e-9, "the CSV records the 80 % throttle asked for")
check(min(r["braking"] for r in rows) == 0.0, "the CSV records the brake released")
check(any(abs(r["braking"] - 0.2) < 1e-9 for r in rows), "the CSV records the 20 % brake asked for")
# the ramps: no faster than the driver's rates (output rows 0.02 s apart)
slopes = [(b["steering"] - a["steering"]) / (b["t"] - a["t"]) for a, b in zip(rows, rows[1:])]
check(max(slopes) <= STEERING_RATE * (1 + 1e-6) and max(slopes) > 0.99 * STEERING_RATE,
      "the steering ramps at the file's rate, %.4f of %.1f 1/s" % (max(slopes), STEERING_RATE))
check(min(slopes) >= -CENTRING_RATE * (1 + 1e-6) and min(slopes) < -0.9 * CENTRING_RATE,
      "the released steering centres at the file's rate, %.4f of %.1f 1/s" % (-min(slopes), CENTRING_RATE))
tslopes = [(b["throttle"] - a["throttle"]) / (b["t"] - a["t"]) for a, b in zip(rows, rows[1:])]
check(max(tslopes) <= THROTTLE_RATE * (1 + 1e-6), "the throttle ramps at most at %.1f 1/s" % THROTTLE_RATE)
check(max(r["forward_speed"] for r in rows) > 0.5, "the vehicle moved (%.2f m/s at most)" % max(r["forward_speed"] for r in rows))

# ---- 2. nobody connected: full brake, the run ends at its duration ------------
csv2 = os.path.join(WORK, "live_alone.csv")
proc, log, url, port, token = start(1, csv2)
try:
    rc = proc.wait(timeout=60)
except subprocess.TimeoutExpired:
    proc.kill()
    rc = None
check(rc == 0, "a run nobody joins ends at its duration (exit %s)" % rc)
rows = read_csv(csv2)
check(abs(rows[-1]["t"] - 1.0) < 1e-6, "... at t = 1 s")
check(all(r["braking"] == 1.0 and r["throttle"] == 0.0 for r in rows), "... holding full brake, zero throttle")

# ---- a port in use: exit code 4 before the run, naming the address ------------
import socket  # noqa: E402

with socket.socket() as taken:
    taken.bind(("127.0.0.1", 0))
    taken.listen()
    busy = taken.getsockname()[1]
    r = subprocess.run([MOTIVE, "run", SCENARIO, "--data-root", CONFIGS, "--set", "Duration [s]=1",
                        "--output", os.path.join(WORK, "busy.csv"), "--live", str(busy)],
                       capture_output=True, text=True, timeout=120)
check(r.returncode == 4 and ("127.0.0.1:%d" % busy) in r.stderr and "in use" in r.stderr,
      "a port in use is refused with exit code 4 naming it (exit %s: %s)" % (r.returncode, r.stderr.strip()[-120:]))

# ---- 3. watching changes nothing: the DLC's own driver, with and without --live
def state_hash(extra):
    r = subprocess.run([MOTIVE, "run", SCENARIO, "--data-root", CONFIGS, "--set", "Duration [s]=1", "--state-hash",
                        "--output", os.path.join(WORK, "hash.csv")] + extra, capture_output=True, text=True, timeout=120)
    m = re.search(r"state hash: ([0-9a-f]+)", r.stdout)
    return r.returncode, m.group(1) if m else None


plain, watched = state_hash([]), state_hash(["--live", "0"])
check(plain[0] == 0 and watched[0] == 0 and plain[1] is not None and plain[1] == watched[1],
      "the PathFollower's run is bitwise the same watched live (state hash %s, %s)" % (plain[1], watched[1]))

# ---- 4. a manual gearbox: the gear the page asks for reaches the CSV --------
chrono = os.path.join(SOURCE, "..", "shared", "chrono-vehicle-data")
manual = os.path.join(chrono, "audi", "json", "audi_ManualTransmissionShafts.json")
if os.path.exists(manual):
    csv4 = os.path.join(WORK, "live_gear.csv")
    cmd = [MOTIVE, "run", SCENARIO, "--data-root", CONFIGS, "--data-root", chrono, "--set", "Duration [s]=30",
           "--set", "Driver Input File=drivers/InteractiveDriver.json",
           "--set", "Transmission Input File=audi/json/audi_ManualTransmissionShafts.json",
           "--set", "Terrain Input File=terrain/flat_1km.yaml", "--output", csv4, "--live", "0"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line, m = "", None
    while not m:
        line = p.stderr.readline()
        if not line:
            break
        m = re.search(r"live view: http://([^/]+)/\?token=(\w+)", line)
    threading.Thread(target=lambda: p.stderr.read(), daemon=True).start()
    if m:
        g = websocket.create_connection("ws://%s/ws?token=%s" % (m.group(1), m.group(2)), timeout=10)
        g.recv()
        start_wall = time.time()
        while time.time() - start_wall < 2.5:  # first gear 1 s, then second (the clutch let in)
            gear = {"gear": 2} if time.time() - start_wall > 1 else {}
            g.send(json.dumps(dict({"type": "input", "steering": 0, "throttle": 0.5, "braking": 0}, **gear)))
            time.sleep(0.03)
        g.send(json.dumps({"type": "stop"}))
        g.close()
    try:
        rc = p.wait(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        rc = None
    rows = read_csv(csv4) if rc == 0 else []
    gears = sorted(set(r["gear"] for r in rows))
    check(rc == 0 and gears == [1.0, 2.0], "a manual gearbox: first, then the second gear asked for (%s)" % gears)
else:
    print("skip the manual gearbox: no Chrono data at", chrono)

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
