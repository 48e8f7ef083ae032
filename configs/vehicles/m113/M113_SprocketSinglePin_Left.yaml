# M113 SinglePin Sprocket Left: the numbers of Chrono's M113/sprocket/M113_SprocketSinglePin_Left.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 SinglePin Sprocket Left
Type: Sprocket
Template: SprocketSinglePin
Number Teeth: 10
Gear Mass: 27.68
Gear Inertia: [0.646, 0.883, 0.646]
Axle Inertia: 0.4
Gear Separation: 0.225
Lateral Backlash: 0.02
Profile:
  Addendum Radius: 0.2605
  Arc Radius: 0.089
  Arc Centers Radius: 0.3
  Assembly Radius: 0.245
Contact Material:
  Coefficient of Friction: 0.4
  Coefficient of Restitution: 0.75
  Properties:
    Young Modulus: 1000000000.0
    Poisson Ratio: 0.3
  Coefficients:
    Normal Stiffness: 200000.0
    Normal Damping: 40.0
    Tangential Stiffness: 200000.0
    Tangential Damping: 20.0
# Motive's opt-in: the SMC friction of Chrono's M113 demo (5e-4 s steps) at any step
Tangential Displacement Time: 5.0e-4
