# M113 Linear Damper Suspension Left: the numbers of Chrono's M113/suspension/M113_TranslationalDamperSuspension_Left.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 Linear Damper Suspension Left
Type: TrackSuspension
Template: TranslationalDamperSuspension
Suspension Arm:
  Mass: 75.26
  COM: [0.144, -0.12, 0.067]
  Inertia: [0.37, 0.77, 0.77]
  Location Chassis: [0.288, -0.12, 0.134]
  Location Wheel: [0, -0.12, 0]
  Radius: 0.03
Torsional Spring:
  Free Angle: 0
  Spring Constant: 25000.0
  Damping Coefficient: 500.0
  Preload: -10000.0
Damper:
  Location Chassis: [-0.3, -0.12, 0.3]
  Location Arm: [0.184, -0.12, -0.106]
  Damping Coefficient: 100.0
Road Wheel Input File: vehicles/m113/M113_DoubleRoadWheel_Left.yaml
