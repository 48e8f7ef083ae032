# M113 SinglePin TrackAssembly Left: the numbers of Chrono's M113/track_assembly/M113_TrackAssemblySinglePin_Left.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 SinglePin TrackAssembly Left
Type: TrackAssembly
Template: TrackAssemblySinglePin
Sprocket:
  Input File: vehicles/m113/M113_SprocketSinglePin_Left.yaml
  Location: [0, 0, 0]
Brake:
  Input File: vehicles/m113/M113_TrackBrakeSimple.yaml
Idler:
  Input File: vehicles/m113/M113_DoubleIdler_Left.yaml
  Location: [-3.95, 0, -0.12]
Suspension Subsystems:
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Left.yaml
    Has Shock: true
    Location: [-0.655, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Left.yaml
    Has Shock: true
    Location: [-1.322, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Left.yaml
    Has Shock: false
    Location: [-1.989, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Left.yaml
    Has Shock: false
    Location: [-2.656, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Left.yaml
    Has Shock: true
    Location: [-3.322, 0, -0.215]
Track Shoes:
  Input File: vehicles/m113/M113_TrackShoeSinglePin.yaml
  Number Shoes: 63
