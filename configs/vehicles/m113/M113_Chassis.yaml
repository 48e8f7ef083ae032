# M113 chassis: the numbers of Chrono's M113/chassis/M113_Chassis.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 chassis
Type: Chassis
Template: RigidChassis
Components:
  - Centroidal Frame:
      Location: [-2.006, 0, 0.406]
      Orientation: [1, 0, 0, 0]
    Mass: 7819.24
    Moments of Inertia: [13983.08, 27287.61, 28805.57]
    Products of Inertia: [0, 0, 0]
    Void: false
Driver Position:
  Location: [0, 0.5, 1.2]
  Orientation: [1, 0, 0, 0]
