# M113 vehicle: the numbers of Chrono's M113/vehicle/M113_Vehicle_SinglePin.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 vehicle
Type: Vehicle
Template: TrackedVehicle
Chassis:
  Input File: vehicles/m113/M113_Chassis.yaml
Track Assemblies:
  - Input File: vehicles/m113/M113_TrackAssemblySinglePin_Left.yaml
    Offset: 1.0795
  - Input File: vehicles/m113/M113_TrackAssemblySinglePin_Right.yaml
    Offset: -1.0795
Driveline:
  Input File: vehicles/m113/M113_SimpleTrackDriveline.yaml
