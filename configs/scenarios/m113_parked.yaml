# Issue 12: the M113 (single-pin track, configs/vehicles/m113) parked on a
# flat rigid patch with full brakes (ramped in over 0.1 s) for 22 s: it
# settles onto its shoes, rocks in pitch and surge as the wrapped chain
# snaps taut (a ~1.3 s rocking whose range decays with a ~3.5 s time
# constant), and then stays put: less than 1 mm of travel over the last
# 10 s (bench/m113_checks.sh; measured 0.49 mm over 12-22 s; the test
# TrackedVehicleParked.BrakedStaysWithin... checks the same).
# Newton's iterations: in fast mode the braked sprockets slip for about a
# second as the wrapped chain snaps taut (docs/plugins.md, issue 12's checks).
Name: M113 parked
Vehicle Input File: vehicles/m113/M113_Vehicle_SinglePin.yaml
Engine Input File: vehicles/m113/M113_EngineSimple.yaml
Transmission Input File: vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: drivers/DataDriver_Brake.json

Initial Location [m]: [0, 0, 0.6]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 22
Vehicle Step [s]: 5.0e-4

Output:
  File: m113_parked.csv
  Rate [Hz]: 50

Integrator:
  Mode: newton
