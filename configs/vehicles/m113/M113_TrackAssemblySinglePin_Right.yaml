# M113 SinglePin TrackAssembly Right: the numbers of Chrono's M113/track_assembly/M113_TrackAssemblySinglePin_Right.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 SinglePin TrackAssembly Right
Type: TrackAssembly
Template: TrackAssemblySinglePin
Sprocket:
  Input File: vehicles/m113/M113_SprocketSinglePin_Right.yaml
  Location: [0, 0, 0]
Brake:
  Input File: vehicles/m113/M113_TrackBrakeSimple.yaml
Idler:
  Input File: vehicles/m113/M113_DoubleIdler_Right.yaml
  Location: [-4.0, 0, -0.12]
Suspension Subsystems:
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: true
    Location: [-0.74, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: true
    Location: [-1.407, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: false
    Location: [-2.074, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: false
    Location: [-2.74, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: true
    Location: [-3.407, 0, -0.215]
Track Shoes:
  Input File: vehicles/m113/M113_TrackShoeSinglePin.yaml
  Number Shoes: 64  # the right running gear sits 8.5 cm further back than the left (Chrono's files)
