# HMMWV tire for the LuGre disc tire (37x12.50R16.5), Motive's own schema:
# Chrono's corpus has no LuGre file.  The numbers are those of Chrono's HMMWV
# LuGre tire: radius 18.15 in, three discs at -5, 0, +5 in across the tread
# (so a 10 in width between the outer discs), per-disc penalty stiffness and
# damping, and the LuGre coefficients in the normalized form
# F = (sigma0 z + sigma1 dz/dt + sigma2 v_r) Fn; only the transport terms
# kappa are Motive's (see the end of the file).
Name: HMMWV LuGre Tire
Type: Tire
Template: LuGreTire

Radius [m]: 0.46101          # 18.15 in
Width [m]: 0.254             # 10 in, outer disc to outer disc
Mass [kg]: 37.6
Inertia [kg.m2]: [3.84, 6.69, 3.84]
Number Of Discs: 3

Normal Stiffness [N/m]: 326332   # each disc
Normal Damping [N.s/m]: 348      # each disc

Friction:
  Longitudinal:
    sigma0 [1/m]: 181
    sigma1 [s/m]: 1
    sigma2 [s/m]: 0.02
    Fc: 0.75
    Fs: 0.84
    vs [m/s]: 0.035
    kappa [1/m]: 5.9       # see below
  Lateral:
    sigma0 [1/m]: 60
    sigma1 [s/m]: 0.1
    sigma2 [s/m]: 0.002
    Fc: 0.75
    Fs: 0.84
    vs [m/s]: 0.035
    kappa [1/m]: 7.6       # see below
  Stribeck Exponent: 0.5   # Canudas de Wit & Tsiotras 1999
  # Chrono's model has no transport term (each direction's optional
  # "kappa [1/m]", default 0, plugins/tires/lugre/lugre_model.h): its tire
  # saturates at the slightest sliding, so the front wheels' static toe
  # (0.023 rad each: the TMeasy run's front slip angles on a straight;
  # 0.02-0.05 rad in the LuGre run's hunting) scrubbed them sideways at full
  # friction, the steering had a dead band and the path follower hunted at
  # up to 0.065 on the DLC's straights.  The kappa above (Motive's opt-in)
  # give the tire the small-slip stiffnesses sigma0 Fz / kappa of Chrono's
  # HMMWV Fiala tire (hmmwv/tire/HMMWV_FialaTire.json: CSLIP 193929 N,
  # CALPHA 50000 N/rad) at the HMMWV's mean static wheel load, 6.3 kN:
  # kappa_x = 181 * 6300 / 193929, kappa_y = 60 * 6300 / 50000.
