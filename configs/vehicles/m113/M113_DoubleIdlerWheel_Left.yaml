# M113 Double IdlerWheel Left: the numbers of Chrono's M113/idler_wheel/M113_DoubleIdlerWheel_Left.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 Double IdlerWheel Left
Type: TrackWheel
Template: DoubleTrackWheel
Wheel:
  Radius: 0.255
  Width: 0.181
  Gap: 0.051
  Mass: 25.76
  Inertia: [0.618, 1.12, 0.618]
Contact Material:
  Coefficient of Friction: 0.4
  Coefficient of Restitution: 0.75
  Properties:
    Young Modulus: 10000000.0
    Poisson Ratio: 0.3
  Coefficients:
    Normal Stiffness: 200000.0
    Normal Damping: 40.0
    Tangential Stiffness: 200000.0
    Tangential Damping: 20.0
