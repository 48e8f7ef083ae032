# Issue 12: the M113 (single-pin track, configs/vehicles/m113) on a flat
# rigid patch (friction 0.9), braked for 1 s, then full throttle with zero
# steering.  Files resolve against configs/.  No "Tire Input File": a
# tracked vehicle has none.
Name: M113 acceleration
Vehicle Input File: vehicles/m113/M113_Vehicle_SinglePin.yaml
Engine Input File: vehicles/m113/M113_EngineSimple.yaml
Transmission Input File: vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: drivers/DataDriver_M113_Accel.json

# chassis frame in the world: the wrapped track's bottom run (about 0.56 m
# below the chassis frame) a few centimetres above the ground
Initial Location [m]: [-100, 0, 0.6]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 11
# 1.25e-4 s: its 1 s mean speeds stay within 0.52 % of a 6.25e-5 s run's
# over 2-11 s.  At 2.5e-4 s the one linearized iteration a step sits on the
# edge of resolving the pin-gear contacts: a change of rounding alone tipped
# that run into the unresolved regime at about 5 s (2.4 m/s at 10 s against
# 0.69; docs/plugins.md, step convergence)
Vehicle Step [s]: 1.25e-4

Output:
  File: m113_accel.csv
  Rate [Hz]: 50

Integrator:
  Mode: fast
