# M113 Idler Right: the numbers of Chrono's M113/idler/M113_DoubleIdler_Right.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 Idler Right
Type: Idler
Template: TranslationalIdler
Carrier:
  Mass: 10.0
  COM: [0, 0.1, 0]
  Inertia: [0.04, 0.04, 0.04]
  Location Wheel: [0, 0, 0]
  Location Chassis: [0, 0.2, 0]
  Visualization Radius: 0.02
  Pitch Angle: 0
Tensioner:
  Location Carrier: [0, 0.2, 0]
  Location Chassis: [0.5, 0.2, 0]
  Preload: 20000.0
  Free Length: 0.75
  Spring Coefficient: 1000000.0
  Damping Coefficient: 14000.0
Idler Wheel Input File: vehicles/m113/M113_DoubleIdlerWheel_Right.yaml
