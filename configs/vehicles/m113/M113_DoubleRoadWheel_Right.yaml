# M113 Double RoadWheel Right: the numbers of Chrono's M113/road_wheel/M113_DoubleRoadWheel_Right.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 Double RoadWheel Right
Type: TrackWheel
Template: DoubleTrackWheel
Wheel:
  Radius: 0.305
  Width: 0.181
  Gap: 0.051
  Mass: 35.56
  Inertia: [1.14, 2.16, 1.14]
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
