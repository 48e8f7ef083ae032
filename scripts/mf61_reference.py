#!/usr/bin/env python3
"""Independent evaluation of the Magic Formula 6.1 steady-state tyre equations.

Written from H.B. Pacejka, "Tire and Vehicle Dynamics", 3rd ed. (2012),
sec. 4.3.2 (eqs. 4.E1-4.E78) and I.J.M. Besselink, A.J.C. Schmeitz,
H.B. Pacejka, "An improved Magic Formula/Swift tyre model that can handle
inflation pressure changes", Vehicle System Dynamics 48 S1 (2010), separately
from Motive's C++ (plugins/tires/mf_tire/mf_model.cpp) and without reading it,
so that the test test_mf_tire_reference compares two evaluations of the book.
Pure Python (the standard library only).

The model choices it shares with MFTire are the documented ones
(plugins/tires/mf_tire/mf_model.h): turn slip (sec. 4.3.3) when the set
gives turn-slip coefficients, from the camber spin alone (no path
curvature: zeta_7 = zeta_8 = 1), else every zeta = 1; the friction decay
with slip speed off, cos'(alpha) = cos(alpha), forward
rolling (sgn Vcx = +1 on Dt, Dr), Mz' = -t (Fy - SVyk), an absent
coefficient 0 (scaling factors 1, PKY4 2), inputs limited to the file's
ranges (a one-signed slip range widened to the symmetric one), below FZMIN
forces scaled by Fz / FZMIN, My's sign by tanh(vx / 0.1).

Usage:
  mf61_reference.py (--tir FILE | --json FILE) --points IN.csv --out OUT.csv
  mf61_reference.py (--tir FILE | --json FILE) --rig RIG.csv --pressure PA --speed V
    compares the rows of a `motive tire-rig` run (its measured kappa, alpha,
    camber, Fz) with the equations; exit status 1 when a force or moment
    differs by more than 1 % or 10 N (N m).
IN.csv columns: kappa, alpha_rad, gamma_rad, Fz_N, p_Pa, vx_mps, omega_radps,
vc_mps (header line): slips, camber, load, pressure, forward speed, wheel
spin (> 0 rolling forward) and the contact speed Vc' of the turn slip.
OUT.csv columns: Fx, Fy, Mx, My, Mz (header line), one row per point.
"""

import argparse
import csv
import json
import math
import sys


# -- reading a property set ---------------------------------------------------

SI_LENGTH = {"meter": 1.0, "m": 1.0, "mm": 1e-3, "millimeter": 1e-3, "cm": 1e-2, "km": 1e3}


def read_tir(path):
    """Keys of a TNO .tir file as {KEY: value}; numbers as float."""
    out = {}
    section = ""
    with open(path, encoding="latin-1") as f:
        for raw in f:
            line = raw.strip()
            if not line or line[0] in "$!":
                continue
            if line.startswith("["):
                section = line.strip("[] ").upper()
                continue
            if "=" not in line:
                continue  # a table row or header
            key, value = line.split("=", 1)
            key = key.strip().upper()
            value = value.split("$", 1)[0].strip()
            if value.startswith("'"):
                value = value.strip("'")
            else:
                try:
                    value = float(value)
                except ValueError:
                    continue
            if key in out:
                continue  # the first occurrence counts
            out[key] = value
    return out


def read_json(path):
    """The corpus's inline form: the .tir sections as JSON objects."""
    with open(path) as f:
        doc = json.load(f)
    out = {}
    for section, body in doc.items():
        if section == "INERTIA" or not isinstance(body, dict):
            continue
        for key, value in body.items():
            out.setdefault(key.upper(), float(value) if isinstance(value, (int, float)) else value)
    return out


def check_si(p):
    units = {k: str(p.get(k, "")).lower() for k in ("LENGTH", "FORCE", "ANGLE")}
    ok = units["LENGTH"] in ("", "meter", "m") and units["FORCE"] in ("", "newton", "n") and \
        units["ANGLE"] in ("", "radians", "radian", "rad")
    if not ok:
        sys.exit("mf61_reference.py: only SI property files are supported, got %s" % units)


def coefficient(p, key):
    default = 1.0 if key.startswith("L") and key not in ("LONGVL",) else 0.0
    if key == "PKY4":
        default = 2.0
    v = p.get(key, default)
    return v if isinstance(v, float) else default


# -- the equations -------------------------------------------------------------

def sign(x):
    return 1.0 if x >= 0 else -1.0


def magic(B, C, D, E, x):
    """D sin(C atan(B x - E (B x - atan(B x)))), eq. 4.6."""
    return D * math.sin(C * math.atan(B * x - E * (B * x - math.atan(B * x))))


def weight(B, C, E, x, shift):
    """cos(C atan(B xs - E (B xs - atan(B xs)))) / the same at the shift (4.E54, 4.E64)."""
    def g(u):
        return math.cos(C * math.atan(B * u - E * (B * u - math.atan(B * u))))
    return g(x + shift) / g(shift)


def limits(lo, hi):
    if lo < 0 < hi:
        return lo, hi
    m = max(abs(lo), abs(hi))
    return -m, m


TURN_SLIP_KEYS = ("PDXP1", "PKYP1", "PDYP1", "PHYP1")


def turn_slip_factors(p, c, dfz, kappa, a_star, g_star, omega, vc):
    """zeta_0 .. zeta_6 and the spin phi (4.76-4.106), or all 1 without turn slip."""
    z = {i: 1.0 for i in range(7)}
    if not any(k in p for k in TURN_SLIP_KEYS):
        return z, 0.0, 0.0, False
    eps_gamma = c("PECP1") * (1 + c("PECP2") * dfz)               # 4.90
    phi = (1 - eps_gamma) * omega * g_star / vc if vc > 0 else 0.0  # camber spin, psi_dot = 0
    R0phi = p["UNLOADED_RADIUS"] * phi
    z[0] = 0.0
    Bxp = c("PDXP1") * (1 + c("PDXP2") * dfz) * math.cos(math.atan(c("PDXP3") * kappa))   # 4.106
    z[1] = math.cos(math.atan(Bxp * R0phi))                                              # 4.105
    Byp = c("PDYP1") * (1 + c("PDYP2") * dfz) * math.cos(math.atan(c("PDYP3") * a_star))  # 4.78
    z[2] = math.cos(math.atan(Byp * (abs(R0phi) + c("PDYP4") * math.sqrt(abs(R0phi)))))   # 4.77
    z[3] = math.cos(math.atan(c("PKYP1") * R0phi ** 2))                                   # 4.79
    z[5] = math.cos(math.atan(c("QDTP1") * R0phi))                                        # 4.91
    z[6] = math.cos(math.atan(c("QBRP1") * R0phi))                                        # 4.102
    return z, phi, eps_gamma, True


def evaluate(p, kappa, alpha, gamma, Fz, pressure, vx, omega=0.0, vc=0.0):
    c = lambda k: coefficient(p, k)  # noqa: E731
    eps = 1e-9
    # the inputs within the fit's ranges
    k_lo, k_hi = limits(p.get("KPUMIN", -1e9), p.get("KPUMAX", 1e9))
    a_lo, a_hi = limits(p.get("ALPMIN", -1e9), p.get("ALPMAX", 1e9))
    g_lo, g_hi = limits(p.get("CAMMIN", -1e9), p.get("CAMMAX", 1e9))
    kappa = min(max(kappa, k_lo), k_hi)
    alpha = min(max(alpha, a_lo), a_hi)
    gamma = min(max(gamma, g_lo), g_hi)
    pressure = min(max(pressure, p.get("PRESMIN", 0.0)), p.get("PRESMAX", 1e12))
    fz_min, fz_max = p.get("FZMIN", 0.0), p.get("FZMAX", 1e12)
    load_scale = Fz / fz_min if Fz < fz_min else 1.0
    Fz = min(max(Fz, fz_min), fz_max)

    R0 = p["UNLOADED_RADIUS"]
    Fz0 = p["FNOMIN"]
    V0 = p.get("LONGVL", 16.7)
    pi0 = p.get("NOMPRES", 0.0)
    Fz0p = Fz0 * c("LFZO")                                  # 4.E1
    dfz = (Fz - Fz0p) / Fz0p                                # 4.E2a
    dpi = (pressure - pi0) / pi0 if pi0 > 0 else 0.0        # 4.E2b
    a_star = math.tan(alpha)                                # 4.E3
    g_star = math.sin(gamma)                                # 4.E4
    Amu = 10.0
    lmux_s, lmuy_s = c("LMUX"), c("LMUY")                   # 4.E7 (no slip-speed decay)
    lmux_p = Amu * lmux_s / (1 + (Amu - 1) * lmux_s)        # 4.E8
    lmuy_p = Amu * lmuy_s / (1 + (Amu - 1) * lmuy_s)

    z, phi, eps_gamma, turn = turn_slip_factors(p, c, dfz, kappa, a_star, g_star, omega, vc)

    # Fx0, 4.E9-4.E18
    SHx = (c("PHX1") + c("PHX2") * dfz) * c("LHX")
    SVx = Fz * (c("PVX1") + c("PVX2") * dfz) * c("LVX") * lmux_p * z[1]
    kx = kappa + SHx
    Cx = c("PCX1") * c("LCX")
    mux = (c("PDX1") + c("PDX2") * dfz) * (1 + c("PPX3") * dpi + c("PPX4") * dpi ** 2) * \
        (1 - c("PDX3") * gamma ** 2) * lmux_s
    Dx = mux * Fz * z[1]
    Ex = min(1.0, (c("PEX1") + c("PEX2") * dfz + c("PEX3") * dfz ** 2) * (1 - c("PEX4") * sign(kx)) * c("LEX"))
    Kxk = Fz * (c("PKX1") + c("PKX2") * dfz) * math.exp(c("PKX3") * dfz) * \
        (1 + c("PPX1") * dpi + c("PPX2") * dpi ** 2) * c("LKX")
    Bx = Kxk / (Cx * Dx + sign(Cx * Dx) * eps)
    Fx0 = magic(Bx, Cx, Dx, Ex, kx) + SVx

    # Fy0, 4.E19-4.E30
    def cornering_stiffness(gs):
        return c("PKY1") * Fz0p * (1 + c("PPY1") * dpi) * (1 - c("PKY3") * abs(gs)) * \
            math.sin(c("PKY4") * math.atan(Fz / Fz0p / ((c("PKY2") + c("PKY5") * gs ** 2) * (1 + c("PPY2") * dpi)))) * \
            z[3] * c("LKY")
    Kya = cornering_stiffness(g_star)
    Kya_p = Kya + sign(Kya) * eps
    SVyg = Fz * (c("PVY3") + c("PVY4") * dfz) * g_star * c("LKYC") * lmuy_p * z[2]
    SVy = Fz * (c("PVY1") + c("PVY2") * dfz) * c("LVY") * lmuy_p * z[2] + SVyg
    Kyg0 = Fz * (c("PKY6") + c("PKY7") * dfz) * (1 + c("PPY5") * dpi) * c("LKYC")
    z4 = 1.0
    if turn:
        # the spin force (4.80-4.89) over the cornering stiffness at zero camber
        Kya0 = cornering_stiffness(0.0)
        CHyp, DHyp, EHyp = c("PHYP1"), c("PHYP2") + c("PHYP3") * dfz, min(1.0, c("PHYP4"))
        KyRp0 = Kyg0 / (1 - eps_gamma)
        BHyp = KyRp0 / (CHyp * DHyp * (Kya0 + sign(Kya0) * eps))
        SHyp = magic(BHyp, CHyp, DHyp, EHyp, p["UNLOADED_RADIUS"] * phi)
        z4 = 1 + SHyp - SVyg / Kya_p                                               # 4.84
    SHy = (c("PHY1") + c("PHY2") * dfz) * c("LHY") + (Kyg0 * g_star - SVyg) / Kya_p * z[0] + z4 - 1
    ay = a_star + SHy
    Cy = c("PCY1") * c("LCY")
    muy = (c("PDY1") + c("PDY2") * dfz) * (1 + c("PPY3") * dpi + c("PPY4") * dpi ** 2) * \
        (1 - c("PDY3") * g_star ** 2) * lmuy_s
    Dy = muy * Fz * z[2]
    Ey = min(1.0, (c("PEY1") + c("PEY2") * dfz) *
             (1 + c("PEY5") * g_star ** 2 - (c("PEY3") + c("PEY4") * g_star) * sign(ay)) * c("LEY"))
    By = Kya / (Cy * Dy + sign(Cy * Dy) * eps)
    Fy0 = magic(By, Cy, Dy, Ey, ay) + SVy

    combined = int(abs(p.get("USE_MODE", 4.0))) % 10 != 3

    # combined Fx, 4.E50-4.E57; combined Fy, 4.E58-4.E67
    Fx, Fy, SVyk = Fx0, Fy0, 0.0
    if combined:
        Bxa = (c("RBX1") + c("RBX3") * g_star ** 2) * math.cos(math.atan(c("RBX2") * kappa)) * c("LXAL")
        Exa = min(1.0, c("REX1") + c("REX2") * dfz)
        Fx = weight(Bxa, c("RCX1"), Exa, a_star, c("RHX1")) * Fx0
        DVyk = muy * Fz * (c("RVY1") + c("RVY2") * dfz + c("RVY3") * g_star) * \
            math.cos(math.atan(c("RVY4") * a_star)) * z[2]
        SVyk = DVyk * math.sin(c("RVY5") * math.atan(c("RVY6") * kappa)) * c("LVYKA")
        Byk = (c("RBY1") + c("RBY4") * g_star ** 2) * math.cos(math.atan(c("RBY2") * (a_star - c("RBY3")))) * c("LYKA")
        Eyk = min(1.0, c("REY1") + c("REY2") * dfz)
        Fy = weight(Byk, c("RCY1"), Eyk, kappa, c("RHY1") + c("RHY2") * dfz) * Fy0 + SVyk

    # Mz, 4.E31-4.E49 and 4.E71-4.E78
    SHt = c("QHZ1") + c("QHZ2") * dfz + (c("QHZ3") + c("QHZ4") * dfz) * g_star
    alpha_t = a_star + SHt
    alpha_r = a_star + SHy + SVy / Kya_p
    Bt = (c("QBZ1") + c("QBZ2") * dfz + c("QBZ3") * dfz ** 2) * \
        (1 + c("QBZ5") * abs(g_star) + c("QBZ6") * g_star ** 2) * c("LKY") / lmuy_s
    Ct = c("QCZ1")
    Dt = Fz * (R0 / Fz0p) * (c("QDZ1") + c("QDZ2") * dfz) * (1 - c("PPZ1") * dpi) * c("LTR") * \
        (1 + c("QDZ3") * abs(g_star) + c("QDZ4") * g_star ** 2) * z[5]
    Et = min(1.0, (c("QEZ1") + c("QEZ2") * dfz + c("QEZ3") * dfz ** 2) *
             (1 + (c("QEZ4") + c("QEZ5") * g_star) * (2 / math.pi) * math.atan(Bt * Ct * alpha_t)))
    Br = (c("QBZ9") * c("LKY") / lmuy_s + c("QBZ10") * By * Cy) * z[6]
    Dr = Fz * R0 * ((c("QDZ6") + c("QDZ7") * dfz) * c("LRES") * z[2] +
                    ((c("QDZ8") + c("QDZ9") * dfz) * (1 + c("PPZ2") * dpi) +
                     (c("QDZ10") + c("QDZ11") * dfz) * abs(g_star)) * g_star * c("LKZC") * z[0]) * \
        lmuy_s * math.cos(alpha)
    if combined:
        ratio = (Kxk / Kya_p) ** 2 * kappa ** 2
        alpha_t = math.sqrt(alpha_t ** 2 + ratio) * sign(alpha_t)
        alpha_r = math.sqrt(alpha_r ** 2 + ratio) * sign(alpha_r)
    trail = Dt * math.cos(Ct * math.atan(Bt * alpha_t - Et * (Bt * alpha_t - math.atan(Bt * alpha_t)))) * \
        math.cos(alpha)
    Mzr = Dr * math.cos(math.atan(Br * alpha_r))
    if combined:
        s = R0 * (c("SSZ1") + c("SSZ2") * (Fy / Fz0p) + (c("SSZ3") + c("SSZ4") * dfz) * g_star) * c("LS")
        Mz = -trail * (Fy - SVyk) + Mzr + s * Fx
    else:
        Mz = -trail * Fy0 + Mzr

    # Mx, 4.E69 with the QSX12-QSX14 terms; My, 4.E70
    Mx = R0 * Fz * c("LMX") * (
        c("QSX1") * c("LVMX") - c("QSX2") * gamma * (1 + c("PPMX1") * dpi) + c("QSX3") * Fy / Fz0 +
        c("QSX4") * math.cos(c("QSX5") * math.atan((c("QSX6") * Fz / Fz0) ** 2)) *
        math.sin(c("QSX7") * gamma + c("QSX8") * math.atan(c("QSX9") * Fy / Fz0)) +
        c("QSX10") * math.atan(c("QSX11") * Fz / Fz0) * gamma) + \
        R0 * c("LMX") * (Fy * (c("QSX13") + c("QSX14") * abs(gamma)) - Fz * c("QSX12") * gamma * abs(gamma))
    vr = vx / V0
    p_ratio = (pressure / pi0) ** c("QSY8") if pi0 > 0 else 1.0
    My = -math.tanh(vx / 0.1) * Fz * R0 * c("LMY") * (
        c("QSY1") + c("QSY2") * Fx / Fz0 + c("QSY3") * abs(vr) + c("QSY4") * vr ** 4 +
        (c("QSY5") + c("QSY6") * Fz / Fz0) * gamma ** 2) * (Fz / Fz0) ** c("QSY7") * p_ratio

    return [v * load_scale for v in (Fx, Fy, Mx, My, Mz)]


def check_rig(p, path, pressure, speed):
    """Largest differences between a tire-rig run and the equations at its slips."""
    names = ("Fx", "Fy", "Mx", "My", "Mz")
    worst = {k: (0.0, 0.0) for k in names}
    bad = 0
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        kappa, alpha, gamma, Fz = (float(r[k]) for k in ("kappa", "alpha", "camber", "Fz"))
        # rolling at the slip on about the unloaded radius: the spin only
        # enters the turn slip, which the rig's zero camber leaves at phi = 0
        omega = speed * (1 + kappa) / p["UNLOADED_RADIUS"]
        vc = math.hypot(speed, speed * math.tan(alpha))
        ref = dict(zip(names, evaluate(p, kappa, alpha, gamma, Fz, pressure, speed, omega, vc)))
        for k in names:
            d = abs(float(r[k]) - ref[k])
            worst[k] = max(worst[k], (d, d / max(abs(ref[k]), 1.0)))
            if d > max(10.0, 0.01 * abs(ref[k])):
                bad += 1
                print("%s: sweep %s kappa %.4f alpha %.4f Fz %.0f: rig %.2f, equations %.2f" %
                      (k, r["sweep"], kappa, alpha, Fz, float(r[k]), ref[k]))
    print("%d rig rows; max |difference| (relative): %s" %
          (len(rows), ", ".join("%s %.3g (%.2g)" % (k, *worst[k]) for k in names)))
    return 1 if bad or not rows else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--tir")
    src.add_argument("--json")
    ap.add_argument("--points")
    ap.add_argument("--out")
    ap.add_argument("--rig")
    ap.add_argument("--pressure", type=float, default=0.0)
    ap.add_argument("--speed", type=float, default=10.0)
    args = ap.parse_args()
    p = read_tir(args.tir) if args.tir else read_json(args.json)
    check_si(p)
    if args.rig:
        sys.exit(check_rig(p, args.rig, args.pressure, args.speed))
    if not (args.points and args.out):
        ap.error("--points and --out, or --rig")
    with open(args.points) as f, open(args.out, "w", newline="") as g:
        rows = csv.reader(f)
        next(rows)
        w = csv.writer(g, lineterminator="\n")
        w.writerow(["Fx", "Fy", "Mx", "My", "Mz"])
        for r in rows:
            kappa, alpha, gamma, Fz, pressure, vx, omega, vc = map(float, r)
            w.writerow(["%.17g" % v for v in evaluate(p, kappa, alpha, gamma, Fz, pressure, vx, omega, vc)])


if __name__ == "__main__":
    main()
