#!/usr/bin/env python3
"""Issue 12's long M113 checks, evaluated from `motive run` CSVs
(bench/m113_checks.sh runs them):

  parked CSV:   travel of the chassis over the last 10 s (issue: < 1 mm), and
                the largest distance from its position at the window's start;
  straight CSV: largest lateral offset from the start line (issue: < 0.1 m
                over 10 s, symmetric vehicle), the speed at 8 s and at the
                end (settled: within 5 %), the engaged gears in order (no
                gear engaged twice: no hunting);
  turn CSV:     a circle fitted to the chassis path over the last 4 s (Kasa
                1976), against the skid-steer kinematic radius
                R = B/2 (w_o + w_i) / (w_o - w_i) from the mean sprocket speeds
                (B = 2 x 1.0795 m, the vehicle file's offsets; slip only makes
                the real radius larger: Wong, Theory of Ground Vehicles, sec.
                7.3), and v / yaw rate.
Usage: m113_checks.py parked.csv straight.csv turn.csv (any may be '-')."""
import csv
import math
import sys


def read(path):
    rows = list(csv.DictReader(open(path)))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def parked(rows):
    end = rows[-1]["t"]
    window = [r for r in rows if r["t"] >= end - 10 - 1e-9]
    a, b = window[0], window[-1]
    travel = math.hypot(b["x"] - a["x"], b["y"] - a["y"])
    worst = max(math.hypot(r["x"] - a["x"], r["y"] - a["y"]) for r in window)
    print(f"parked: {a['t']:.2f}-{b['t']:.2f} s: travel {1000 * travel:.2f} mm (issue: < 1 mm), "
          f"largest excursion {1000 * worst:.2f} mm; tensioner {b['track_tension_L [N]']:.0f} / "
          f"{b['track_tension_R [N]']:.0f} N")


def straight(rows):
    y0 = rows[0]["y"]
    worst = max(abs(r["y"] - y0) for r in rows)
    end = rows[-1]["t"]
    v_end = rows[-1]["forward_speed"]
    v_8 = min(rows, key=lambda r: abs(r["t"] - (end - 2)))["forward_speed"]
    gears = [rows[0]["gear"]]
    for r in rows:
        if r["gear"] != gears[-1]:
            gears.append(r["gear"])
    hunting = len(set(gears)) != len(gears)
    print(f"straight: {end:.1f} s: largest lateral offset {worst:.3f} m (issue: < 0.1 m), final yaw "
          f"{rows[-1]['yaw']:.4f} rad; speed {v_8:.2f} m/s at {end - 2:.0f} s, {v_end:.2f} m/s at {end:.0f} s "
          f"({'settled' if abs(v_end - v_8) <= 0.05 * abs(v_end) else 'not settled'} within 5 %); gears "
          f"{[int(g) for g in gears]} ({'hunting' if hunting else 'no hunting'})")


def turn(rows):
    end = rows[-1]["t"]
    w = [r for r in rows if r["t"] >= end - 4 - 1e-9]
    # Kasa fit: x^2 + y^2 + D x + E y + F = 0, least squares by the normal
    # equations (3 x 3, Cramer's rule), about the window's mean point
    mx = sum(r["x"] for r in w) / len(w)
    my = sum(r["y"] for r in w) / len(w)
    rows_ = [(r["x"] - mx, r["y"] - my, 1.0) for r in w]
    rhs = [-(a * a + b * b) for a, b, _ in rows_]
    N = [[sum(p[i] * p[j] for p in rows_) for j in range(3)] for i in range(3)]
    g = [sum(p[i] * q for p, q in zip(rows_, rhs)) for i in range(3)]

    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))

    d0 = det(N)
    D, E, F = (det([[g[r] if c == k else N[r][c] for c in range(3)] for r in range(3)]) / d0 for k in range(3))
    radius = math.sqrt(0.25 * (D * D + E * E) - F)
    n = len(w)
    wl = sum(r["sprocket_speed_L [rad/s]"] for r in w) / n
    wr = sum(r["sprocket_speed_R [rad/s]"] for r in w) / n
    v = sum(r["forward_speed"] for r in w) / n
    yaw_rate = (w[-1]["yaw"] - w[0]["yaw"]) / (w[-1]["t"] - w[0]["t"])
    B = 2 * 1.0795
    outer, inner = (wr, wl) if yaw_rate > 0 else (wl, wr)
    kin = 0.5 * B * (outer + inner) / (outer - inner) if outer != inner else math.inf
    print(f"turn: {w[0]['t']:.1f}-{end:.1f} s: yaw rate {yaw_rate:+.4f} rad/s at {v:.2f} m/s; fitted radius "
          f"{radius:.1f} m, v / yaw rate {v / yaw_rate:.1f} m; sprockets inner {inner:.3f}, outer {outer:.3f} rad/s: "
          f"kinematic radius {kin:.1f} m (the real one {'>=' if radius >= kin else '<'} it)")


for path, check in zip(sys.argv[1:4], (parked, straight, turn)):
    if path != "-":
        check(read(path))
