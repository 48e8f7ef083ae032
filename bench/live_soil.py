#!/usr/bin/env python3
"""What the live view costs on the SCM soil, and whether it keeps real time:
the HMMWV on 5 cm SCM soil (configs/scenarios/hmmwv_scm.yaml, its own
DataDriver, D s, default 10), N times each (default 3), interleaved:

  plain   without --live: the RTF motive reports (loop wall / simulated);
  alone   --live 0, nobody connected;
  watched --live 0 with a WebSocket client (Debian's python3-websocket)
          reading every frame and soil message, as a page does.

For the live runs: the computing's RTF (`live view: ... without the pacing's
sleeps`), the pacing (the simulated time over the wall time from the URL's
printing to the end of the loop, `live view: N frames`: 1.00 is real time) and,
watched, the frames' own pacing (simulated time over wall time between the
first and last frame the client got) and the soil traffic.  Timings on a
shared machine are noisy: repeat, and compare medians.

usage: bench/live_soil.py [N] [D]   (from the source folder, after building motive)"""
import os
import re
import statistics
import struct
import subprocess
import sys
import tempfile
import threading
import time

import websocket

N = int(sys.argv[1]) if len(sys.argv) > 1 else 3
D = float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
CLI = os.path.abspath("build/release/bin/motive")
SCENARIO = os.path.abspath("configs/scenarios/hmmwv_scm.yaml")
CONFIGS = os.path.abspath("configs")
work = tempfile.mkdtemp()


def run(mode):
    cmd = [CLI, "run", SCENARIO, "--data-root", CONFIGS, "--set", "Duration [s]=%g" % D,
           "--output", os.path.join(work, mode + ".csv")] + (["--live", "0"] if mode != "plain" else [])
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=work)
    err = {"text": "", "end": None}

    def drain():
        # when the loop's end is printed, seen as it comes
        for c in iter(lambda: p.stderr.read(1), ""):
            err["text"] += c
            if err["end"] is None and c == ";" and re.search(r"live view: \d+ frames;$", err["text"]):
                err["end"] = time.monotonic()
    threading.Thread(target=drain, daemon=True).start()
    result = {}
    if mode != "plain":
        while not re.search(r"live view: http", err["text"]) and p.poll() is None:
            time.sleep(0.01)
        started = time.monotonic()
        if mode == "watched":
            m = re.search(r"live view: http://([^/]+)/\?token=(\w+)", err["text"])
            ws = websocket.create_connection("ws://%s/ws?token=%s" % m.groups(), timeout=30)
            ws.recv()
            first = last = None
            soil_msgs = soil_nodes = soil_bytes = 0
            while True:
                try:
                    op, data = ws.recv_data()
                except Exception:
                    break
                if op == websocket.ABNF.OPCODE_CLOSE:
                    break
                if op != websocket.ABNF.OPCODE_BINARY:
                    continue
                if struct.unpack_from("<I", data)[0] == 0x7FC05011:
                    soil_msgs += 1
                    soil_nodes += struct.unpack_from("<I", data, 4)[0]
                    soil_bytes += len(data)
                    continue
                t = struct.unpack_from("<f", data)[0]
                now = time.monotonic()
                first = first or (now, t)
                last = (now, t)
            result["frames pacing"] = (last[1] - first[1]) / (last[0] - first[0])
            result["soil"] = (soil_msgs, soil_nodes, soil_bytes)
        # the end of the loop: finish() prints its figures before the soil's
        # own output files (the SCM's images) are written
        p.wait()
        time.sleep(0.1)
        result["pacing"] = D / (err["end"] - started)
        result["rtf"] = float(re.search(r"real-time factor ([0-9.]+) without", err["text"]).group(1))
    else:
        p.wait()
        result["rtf"] = float(re.findall(r"real-time factor ([0-9.]+)", err["text"])[-1])
    return result


results = {"plain": [], "alone": [], "watched": []}
for i in range(N):
    for mode in results:
        r = run(mode)
        results[mode].append(r)
        print("run %d %-8s" % (i + 1, mode), " ".join("%s %s" % (k, ("%.4f" % v) if isinstance(v, float) else v)
                                                    for k, v in r.items()), flush=True)
for mode, rs in results.items():
    line = "median %-8s computing RTF %.4f" % (mode, statistics.median(r["rtf"] for r in rs))
    if mode != "plain":
        line += ", sim / wall %.4f" % statistics.median(r["pacing"] for r in rs)
    if mode == "watched":
        line += ", frames' sim / wall %.4f" % statistics.median(r["frames pacing"] for r in rs)
        line += ", soil %s messages / nodes / bytes a run" % (rs[-1]["soil"],)
    print(line)
