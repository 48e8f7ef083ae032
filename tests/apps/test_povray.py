#!/usr/bin/env python3
"""`motive run --povray DIR` on the HMMWV double lane change (1 s): one frame
renders with Debian's povray (small, as PPM) and the image is not uniform
(the sky, the ground and the vehicle give many colours, and the middle of
the chase camera's view, where the vehicle is, differs from its top rows,
the sky).

Usage: test_povray.py MOTIVE_CLI SOURCE_DIR WORK_DIR
Exits 77 (ctest: skipped) when povray is absent.
"""
import os
import shutil
import subprocess
import sys


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    # P6 header: magic, width, height, maxval, one whitespace, then the pixels
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    pos += 1
    assert fields[0] == b"P6", fields[0]
    w, h, maxval = int(fields[1]), int(fields[2]), int(fields[3])
    step = 2 if maxval > 255 else 1
    px = data[pos:]
    return w, h, [tuple(px[(i * 3 + c) * step] for c in range(3)) for i in range(w * h)]


def main():
    cli, source, work = sys.argv[1:4]
    if not shutil.which("povray"):
        print("SKIP: povray is not installed (scripts/install-deps.sh installs it)")
        return 77
    os.makedirs(work, exist_ok=True)
    pov = os.path.join(work, "pov")
    shutil.rmtree(pov, ignore_errors=True)
    run = subprocess.run([cli, "run", os.path.join(source, "configs/scenarios/hmmwv_dlc.yaml"), "--data-root",
                          os.path.join(source, "configs"), "--output", os.path.join(work, "povray.csv"),
                          "--set", "Duration [s]=1", "--povray", pov], capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stdout, run.stderr)
        print("FAIL: motive run --povray exited with", run.returncode)
        return 1
    frames = sorted(f for f in os.listdir(pov) if f.startswith("frame_") and f.endswith(".pov"))
    # 1 s at the scenario's 50 Hz output: rows at t = 0, 0.02, ..., 1
    if len(frames) != 51 or not os.path.exists(os.path.join(pov, "scene.inc")):
        print(f"FAIL: {len(frames)} frames (expected 51) or no scene.inc")
        return 1
    r = subprocess.run(["povray", "+I" + frames[-1], "+Oframe.ppm", "+FP", "+W160", "+H90", "-D", "-GA"],
                       cwd=pov, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stderr[-3000:])
        print("FAIL: povray exited with", r.returncode)
        return 1
    w, h, px = read_ppm(os.path.join(pov, "frame.ppm"))
    colours = len(set(px))
    top = px[: w * 5]
    middle = [px[y * w + x] for y in range(int(0.4 * h), int(0.7 * h)) for x in range(int(0.4 * w), int(0.6 * w))]
    mean = lambda pts: [sum(p[c] for p in pts) / len(pts) for c in range(3)]
    gap = max(abs(a - b) for a, b in zip(mean(top), mean(middle)))
    print(f"{w}x{h} image: {colours} distinct colours; mean colour of the top rows {mean(top)}, "
          f"of the middle {mean(middle)}")
    failures = []
    if colours < 20:
        failures.append(f"the image is (nearly) uniform: {colours} colours")
    if gap < 20:
        failures.append("the middle of the view (the vehicle) looks like the sky")
    for f in failures:
        print("FAIL:", f)
    print("PASS" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
