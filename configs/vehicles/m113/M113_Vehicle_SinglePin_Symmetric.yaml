# M113 vehicle, mirror-symmetric about its x-z plane (Motive's own variant of
# Chrono's M113/vehicle/M113_Vehicle_SinglePin.json): the right track assembly
# is the left one mirrored (M113_TrackAssemblySinglePin_Right_Symmetric.yaml),
# everything else as M113_Vehicle_SinglePin.yaml.
Name: M113 vehicle symmetric
Type: Vehicle
Template: TrackedVehicle
Chassis:
  Input File: vehicles/m113/M113_Chassis.yaml
Track Assemblies:
  - Input File: vehicles/m113/M113_TrackAssemblySinglePin_Left.yaml
    Offset: 1.0795
  - Input File: vehicles/m113/M113_TrackAssemblySinglePin_Right_Symmetric.yaml
    Offset: -1.0795
Driveline:
  Input File: vehicles/m113/M113_SimpleTrackDriveline.yaml
