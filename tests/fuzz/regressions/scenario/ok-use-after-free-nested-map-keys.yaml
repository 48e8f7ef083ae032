# Issue 12: the M113 (single-pin track, configs/vehicles/m113) on a flat
# rigid patch (friction 0.9): full throttle, and after 3 s steering 0.5
# (a left turn) for 7 s.  Files resolve against configs/.  No "Tire Input File": a
# tracked vehicle has none.
Name: M113 turn
Vehicle Input File: vehicles/m113/M113_Vehicle_SinglePin.yaml
Engine Input File: vehicles/m113/M113_EngineSimple.yaml
Transmission Input File: vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: drivers/DataDriver_M113_Turn.json

# chassis frame in the world: the wrapped track's bottom run (about 0.56 m
# below the chassis frame) a few centimetres above the ground
Initial Location [m]: [-100, 0, 0.6]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 10
Vehicle Step [s]: 5.0e-4

Output:
  File: m113_turn.csv
  Rate [Hz]: 50

Integrator:
  Mode: fast
