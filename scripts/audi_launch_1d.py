#!/usr/bin/env python3
"""One-dimensional launch model of Chrono's Audi files (issue 14.3).

Straight-line launch on flat ground: braked until 2 s, then a constant
throttle (the scenario configs/scenarios/audi_half_throttle.yaml).  Every
number is read from the corpus files (../shared/chrono-vehicle-data/audi/json
or --corpus): the engine maps, the gear and conical ratios, the shift points,
the masses and spin inertias of wheels, tires, axles, driveshaft and
differential box, the tire's PAC2002 coefficients and vertical stiffness,
the chassis' centre of mass (for the load transfer).

Degrees of freedom: the vehicle's speed, the driven axle's spin (open
differential, straight line: both wheels alike), the undriven axle's spin.
The engine and gearbox are kinematic (EngineSimpleMap and
AutomaticTransmissionSimpleMap have no shafts of their own in Chrono), the
shift rule is the simple map's (up above the upshift speed, down below the
downshift speed, one gear per step).  Axle loads: static lever rule plus the
steady load transfer m a h / L.

Two tire models, both on the file's pure-slip PAC2002 Fx (Pacejka 2006,
eqs. 4.E9-4.E18; no alpha on a straight line):
  chrono  the equations of Chrono::Vehicle's ChPac02Tire (release 9/10), as
          read from its source: steady state, kappa = (omega r_e - vx) /
          (|vx| + 0.1), r_e = R0 - d/3 (d the deflection), the MF argument
          B kappa limited to +-(pi/2 - 0.01) and B = K / (C D + 0.1); below
          1 m/s a Dahl bristle (stiffness 1e5 N/m, damping 5e3 N s/m, limit
          (mu_road / mu0) Fz, trapezoidal rule over the step) whose force is
          blended into the MF force by a sine step between 1 and 3 m/s (its
          friction-ellipsis combination is left out: with the slip angle of
          a straight line, the shifts S_Hy + S_Vy / K_y of 0.6 mrad, it
          scales Fx by less than 0.1 % at the driven wheels' slip);
  motive  Motive's Pac02Tire (plugins/tires/pac02/pac02_tire.h): first-
          order relaxation of kappa over sigma_kappa (PTX1..3, at least
          120 m/s x step), the 10 ms tread damper, same r_e.
The driving torque reaches the ground over the loaded radius R0 - d.

Prints the speed and the engine speed per unit speed at 0.5 ... 5 s after
the throttle for several variants.  No timing, no third-party module.
"""
import argparse
import json
import math
import os
import re


def load_json(path):
    text = open(path).read()
    text = re.sub(r"//[^\n]*", "", text)  # Chrono's files carry // comments
    return json.loads(text)


def load_tir(path):
    c = {}
    for line in open(path):
        if "=" not in line or line.lstrip()[:1] in ("$", "!", "["):
            continue
        key, value = line.split("=", 1)
        value = value.split("$")[0].strip()
        try:
            c[key.strip()] = float(value)
        except ValueError:
            pass
    return c


def interp(table, x):
    if x <= table[0][0]:
        return table[0][1]
    for (x0, y0), (x1, y1) in zip(table, table[1:]):
        if x <= x1:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return table[-1][1]


def sine_step(x, x1, x2):
    if x <= x1:
        return 0.0
    if x >= x2:
        return 1.0
    u = (x - x1) / (x2 - x1)
    return u - math.sin(2 * math.pi * u) / (2 * math.pi)


class Files:
    def __init__(self, corpus):
        d = os.path.join(corpus, "audi/json")
        eng = load_json(os.path.join(d, "audi_EngineSimpleMap.json"))
        box = load_json(os.path.join(d, "audi_AutomaticTransmissionSimpleMap.json"))["Gear Box"]
        dl = load_json(os.path.join(d, "audi_Driveline2WD.json"))
        veh = load_json(os.path.join(d, "audi_Vehicle.json"))
        wheel = load_json(os.path.join(d, "audi_Wheel.json"))
        tire = load_json(os.path.join(d, "audi_Pac02Tire.json"))
        susp = load_json(os.path.join(d, "audi_DoubleWishbone.json"))
        chassis = load_json(os.path.join(d, "audi_Chassis.json"))
        rack = load_json(os.path.join(d, "audi_RackPinion.json"))
        self.tir = load_tir(os.path.join(corpus, tire["TIR Specification File"]))
        self.max_rpm = eng["Maximal Engine Speed RPM"]
        self.full = eng["Map Full Throttle"]
        self.zero = eng["Map Zero Throttle"]
        self.gears = box["Forward Gear Ratios"]
        self.down = [p[0] for p in box["Shift Points Map RPM"]]
        self.up = [p[1] for p in box["Shift Points Map RPM"]]
        self.conical = dl["Gear Ratio"]["Conical Gear"]
        self.J_driveshaft = dl["Shaft Inertia"]["Driveshaft"]
        self.J_diffbox = dl["Shaft Inertia"]["Differential Box"]
        # spin inertia of one wheel: rim, tire, axle shaft, spindle
        self.J_wheel = wheel["Inertia"][1] + tire["Inertia"][1] + susp["Axle"]["Inertia"] + susp["Spindle"]["Inertia"][1]
        corner = sum(susp[k]["Mass"] for k in ("Spindle", "Upright", "Upper Control Arm", "Lower Control Arm"))
        corner += wheel["Mass"] + tire["Mass"]
        body = chassis["Components"][0]
        self.mass = body["Mass"] + 4 * corner + rack["Steering Link"]["Mass"]
        self.mu0 = tire["Coefficient of Friction"]
        xs = [a["Suspension Location"][0] for a in veh["Axles"]]
        self.x_front, self.x_rear = xs[0], xs[1]
        self.cg_x = body["Centroidal Frame"]["Location"][0]
        # centre-of-mass height above the ground: the chassis' COM over the
        # wheel centre (suspension location + spindle COM), plus the loaded radius
        wheel_centre_z = veh["Axles"][0]["Suspension Location"][2] + susp["Spindle"]["COM"][2]
        self.cg_over_wheel_centre = body["Centroidal Frame"]["Location"][2] - wheel_centre_z
        self.driven = veh["Driveline"]["Suspension Indexes"][0]


def fx_pure(c, kappa, Fz, mu_scale, chrono):
    """PAC2002 pure longitudinal slip force, Pacejka 2006 eqs. 4.E9-4.E18."""
    Fz0 = c["FNOMIN"] * c.get("LFZO", 1)
    dfz = (Fz - Fz0) / Fz0
    Cx = c["PCX1"] * c.get("LCX", 1)
    SHx = (c["PHX1"] + c["PHX2"] * dfz) * c.get("LHX", 1)
    # Motive scales S_Vx with the road's friction (it multiplies LMUX), Chrono does not
    SVx = Fz * (c["PVX1"] + c["PVX2"] * dfz) * c.get("LVX", 1) * c.get("LMUX", 1) * (1 if chrono else mu_scale)
    kx = kappa + SHx
    Ex = min(1.0, (c["PEX1"] + c["PEX2"] * dfz + c["PEX3"] * dfz * dfz) * (1 - c["PEX4"] * (1 if kx >= 0 else -1)) * c.get("LEX", 1))
    Dx = mu_scale * (c["PDX1"] + c["PDX2"] * dfz) * c.get("LMUX", 1) * Fz
    Kx = Fz * (c["PKX1"] + c["PKX2"] * dfz) * math.exp(c["PKX3"] * dfz) * c.get("LKX", 1)
    if chrono:
        X = max(-math.pi / 2 + 0.01, min(math.pi / 2 - 0.01, Kx / (Cx * Dx + 0.1) * kx))
    else:
        X = Kx / (Cx * Dx) * kx
    return Dx * math.sin(Cx * math.atan(X - Ex * (X - math.atan(X)))) + SVx, Kx, Dx


class ChronoPac02:
    def __init__(self, f, mu_road, dahl=True, divisor=0.1):
        self.f, self.mu_scale, self.dahl, self.eps = f, min(max(mu_road, 0.1), 1.0) / f.mu0, dahl, divisor
        self.z = 0.0

    def force(self, v, omega, Fz, h):
        c = self.f.tir
        d = Fz / c["VERTICAL_STIFFNESS"]
        r_e = c["UNLOADED_RADIUS"] - d / 3
        vsx = v - omega * r_e
        kappa = max(-1.0, min(1.0, -vsx / (abs(v) + self.eps)))
        F_mf = fx_pure(c, kappa, Fz, self.mu_scale, True)[0]
        if not self.dahl:
            return F_mf, kappa
        s0, s1, fc = 1e5, 5e3, Fz * self.mu_scale
        F_d = -(s0 * self.z + s1 * (vsx - s0 * self.z * abs(vsx) / fc))
        F_d = max(-fc, min(fc, F_d))
        self.z = (2 * self.z * fc + 2 * fc * h * vsx - self.z * h * s0 * abs(vsx)) / (2 * fc + h * s0 * abs(vsx))
        b = sine_step(abs(v), 1.0, 3.0)
        return (1 - b) * F_d + b * F_mf, kappa


class MotivePac02:
    tread_time = 10e-3  # s, magic_formula_tire.h

    def __init__(self, f, mu_road):
        self.f, self.mu_scale = f, mu_road / f.mu0
        self.k = 0.0

    def force(self, v, omega, Fz, h):
        c = self.f.tir
        R0, Fz0 = c["UNLOADED_RADIUS"], c["FNOMIN"] * c.get("LFZO", 1)
        r_e = R0 - Fz / c["VERTICAL_STIFFNESS"] / 3
        vsx = v - omega * r_e
        dfz = (Fz - Fz0) / Fz0
        sigma = Fz * (c["PTX1"] + c["PTX2"] * dfz) * math.exp(-c["PTX3"] * dfz) * R0 / Fz0
        sigma = max(sigma, 120 * h)
        rate = (-vsx - abs(v) * self.k) / sigma
        F, Kx, Dx = fx_pure(c, self.k, Fz, self.mu_scale, False)
        F += self.tread_time * Kx * rate
        self.k = (self.k - h * vsx / sigma) / (1 + h * abs(v) / sigma)
        peak = min(1.5, 2 * abs(c["PCX1"] * Dx / Kx))
        limit = peak + min(1.0, abs(v) / c.get("VXLOW", 1.0)) * (1.5 - peak)
        self.k = max(-limit, min(limit, self.k))
        return F, self.k


def simulate(f, tire, throttle=0.5, crank_inertia=0.0, driveline_inertia=True, wheel_inertia=True,
             mu_road=0.9, h=1e-3, duration=5.0, times=(0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0)):
    g = 9.81
    c = f.tir
    L = f.x_front - f.x_rear
    W = f.mass * g
    front_static = W * (f.cg_x - f.x_rear) / L / 2  # per tire
    rear_static = W / 2 - front_static
    kz = c["VERTICAL_STIFFNESS"]
    h_cg = f.cg_over_wheel_centre + c["UNLOADED_RADIUS"] - front_static / kz
    Jw = f.J_wheel if wheel_inertia else 0.0
    J_dl = (f.J_driveshaft / f.conical ** 2 + f.J_diffbox) if driveline_inertia else 0.0
    tires = {"front": (tire(f, mu_road), tire(f, mu_road)), "rear": (tire(f, mu_road), tire(f, mu_road))}
    v = w_drv = w_free = a = 0.0
    gear = 0
    out = {}
    n = int(round(duration / h))
    for i in range(1, n + 1):
        t = i * h
        dFz = f.mass * a * h_cg / L / 2
        Fz_drv = front_static - dFz if f.driven == 0 else rear_static + dFz
        Fz_free = rear_static + dFz if f.driven == 0 else front_static - dFz
        G = 1 / (f.gears[gear] * f.conical)
        rpm = w_drv * G * 30 / math.pi
        if gear < len(f.gears) - 1 and rpm > f.up[gear]:
            gear += 1
        elif gear > 0 and rpm < f.down[gear]:
            gear -= 1
        G = 1 / (f.gears[gear] * f.conical)
        n_e = min(max(w_drv * G * 30 / math.pi, 0.0), f.max_rpm)
        T = (1 - throttle) * interp(f.zero, n_e) + throttle * interp(f.full, n_e)
        J_drv = 2 * Jw + J_dl + crank_inertia * G * G
        drv, free = (tires["front"], tires["rear"]) if f.driven == 0 else (tires["rear"], tires["front"])
        F_drv, kappa = drv[0].force(v, w_drv, Fz_drv, h)
        drv[1].force(v, w_drv, Fz_drv, h)
        F_free, _ = free[0].force(v, w_free, Fz_free, h)
        free[1].force(v, w_free, Fz_free, h)
        R_drv = c["UNLOADED_RADIUS"] - Fz_drv / kz
        R_free = c["UNLOADED_RADIUS"] - Fz_free / kz
        a = 2 * (F_drv + F_free) / f.mass
        w_drv += h * (G * T - 2 * F_drv * R_drv) / J_drv
        w_free += h * (-2 * F_free * R_free) / (2 * Jw)
        v += h * a
        for tt in times:
            if abs(t - tt) < h / 2:
                out[tt] = (v, rpm / v if v > 0.05 else float("nan"), gear + 1, kappa)
    return out


def hand(f, rpm_per_v, throttle=0.5, inertia=True, h=1e-4, duration=2.0):
    """The hand calculation: first gear, a fixed engine speed per unit speed
    (no tire model), dv/dt = G T(n) / (R m_eff), m_eff = m + J / R^2 with J
    every spin inertia at the driven and free wheels, R the loaded radius."""
    c = f.tir
    G = 1 / (f.gears[0] * f.conical)
    R = c["UNLOADED_RADIUS"] - f.mass * 9.81 / 4 / c["VERTICAL_STIFFNESS"]
    J = (4 * f.J_wheel + f.J_driveshaft / f.conical ** 2 + f.J_diffbox) if inertia else 0.0
    m_eff = f.mass + J / R ** 2
    v = 0.0
    for _ in range(int(round(duration / h))):
        n = min(max(rpm_per_v * v, 0.0), f.max_rpm)
        v += h * G * ((1 - throttle) * interp(f.zero, n) + throttle * interp(f.full, n)) / (R * m_eff)
    return v


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--corpus", default=os.path.join(here, "../../shared/chrono-vehicle-data"))
    p.add_argument("--throttle", type=float, default=0.5)
    a = p.parse_args()
    f = Files(a.corpus)
    print(f"mass {f.mass:.2f} kg, wheel spin inertia {f.J_wheel:.4f} kg m^2, "
          f"driveline at the wheels {f.J_driveshaft / f.conical ** 2 + f.J_diffbox:.2f} kg m^2, throttle {a.throttle}")
    variants = [
        ("Chrono ChPac02Tire equations, no crank inertia", dict(tire=ChronoPac02)),
        ("  same, crank 1e-3 kg m^2 (Motive's default)", dict(tire=ChronoPac02, crank_inertia=1e-3)),
        ("  same, no Dahl blend below 3 m/s", dict(tire=lambda f, mu: ChronoPac02(f, mu, dahl=False))),
        ("  same, kappa over |vx| + 1 mm/s (not 0.1 m/s)", dict(tire=lambda f, mu: ChronoPac02(f, mu, divisor=1e-3))),
        ("  same, no driveshaft/diff-box inertia", dict(tire=ChronoPac02, driveline_inertia=False)),
        ("Motive Pac02Tire (relaxation), crank 1e-3", dict(tire=MotivePac02, crank_inertia=1e-3)),
    ]
    for name, kw in variants:
        r = simulate(f, throttle=a.throttle, **kw)
        cells = "  ".join(f"{t:g}s {v:6.3f}" for t, (v, _, _, _) in sorted(r.items()))
        k1 = [k for t, (_, k, g, _) in sorted(r.items()) if g == 1 and t >= 1.0]
        rpmv = f"{sum(k1) / len(k1):5.1f}" if k1 else "  -  "
        print(f"{name:48s} {cells}   rpm per m/s in 1st (t>=1 s) {rpmv}")
    c = f.tir
    r_e = c["UNLOADED_RADIUS"] - f.mass * 9.81 / 4 / c["VERTICAL_STIFFNESS"] / 3
    free = 30 / math.pi / (f.gears[0] * f.conical * r_e)
    print(f"hand calculation, v at 2 s: no slip ({free:.1f} rpm per m/s) {hand(f, free, a.throttle):.3f}; "
          f"491 rpm per m/s {hand(f, 491, a.throttle):.3f}; 550 rpm per m/s {hand(f, 550, a.throttle):.3f}, "
          f"the same without any spin inertia {hand(f, 550, a.throttle, inertia=False):.3f}")


if __name__ == "__main__":
    main()
