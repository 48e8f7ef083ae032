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
# 5e-4 s, the step of Chrono's M113 demo.  The pin-gear friction is
# Chrono's SMC one-step law, held by Motive's M113 sprocket files at that
# step's 5e-4 s whatever the step ("Tangential Displacement Time"), so the
# step changes only the integration: the 1 s mean speeds of a 1.25e-4 s run
# differ by at most 0.9 % (a 3.125e-5 s run's by 2.3 %: docs/plugins.md,
# step convergence)
Vehicle Step [s]: 5.0e-4

Output:
  File: m113_accel.csv
  Rate [Hz]: 50

Integrator:
  Mode: fast
