# M113 SinglePin TrackAssembly Right, symmetric to the left (Motive's own
# variant, not a Chrono file): the right side's sprocket, idler and
# suspension files (their y mirrored) at the left assembly's locations, with
# its 63 shoes.  Chrono's right assembly (M113_TrackAssemblySinglePin_Right)
# sits 8.5 cm further back with 64 shoes; this one makes the vehicle
# M113_Vehicle_SinglePin_Symmetric.yaml mirror-symmetric about x-z, for the
# checks that need a symmetric vehicle (issue 12: straight line within 0.1 m).
Name: M113 SinglePin TrackAssembly Right Symmetric
Type: TrackAssembly
Template: TrackAssemblySinglePin
Sprocket:
  Input File: vehicles/m113/M113_SprocketSinglePin_Right.yaml
  Location: [0, 0, 0]
Brake:
  Input File: vehicles/m113/M113_TrackBrakeSimple.yaml
Idler:
  Input File: vehicles/m113/M113_DoubleIdler_Right.yaml
  Location: [-3.95, 0, -0.12]
Suspension Subsystems:
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: true
    Location: [-0.655, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: true
    Location: [-1.322, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: false
    Location: [-1.989, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: false
    Location: [-2.656, 0, -0.215]
  - Input File: vehicles/m113/M113_TranslationalDamperSuspension_Right.yaml
    Has Shock: true
    Location: [-3.322, 0, -0.215]
Track Shoes:
  Input File: vehicles/m113/M113_TrackShoeSinglePin.yaml
  Number Shoes: 63
