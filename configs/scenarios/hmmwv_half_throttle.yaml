# Issue 14: the 4WD HMMWV (shafts engine, torque converter, TMeasy; Chrono's
# numbers, instantaneous shifts as in Chrono, for comparison with Chrono's
# run) on flat rigid ground in a straight line: braked 2 s, then half
# throttle, zero steering.
# Files resolve against configs/.
Name: HMMWV half_throttle
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml
Terrain Input File: terrain/flat_1km.yaml
Driver Input File: drivers/DataDriver_HalfThrottle.json

# chassis frame in the world, dropped onto the ground
Initial Location [m]: [-480, 0, 0.6]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 14
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3

Output:
  File: hmmwv_half_throttle.csv
  Rate [Hz]: 500

Integrator:
  Mode: fast
