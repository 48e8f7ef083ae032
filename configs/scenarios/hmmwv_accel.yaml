# Issue 14: the 4WD HMMWV (shafts engine, torque converter shifting over
# 0.3 s, "Shift Duration"; TMeasy) on flat rigid ground in a straight line:
# full throttle from rest (braked 2 s while it settles), zero steering, to
# top gear.  tests/vehicles/test_hmmwv_launch.cpp runs it.
# Files resolve against configs/.
Name: HMMWV accel
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts_Powershift.yaml
Terrain Input File: terrain/flat_1km.yaml
Driver Input File: drivers/DataDriver_FullThrottle.json

# chassis frame in the world, dropped onto the ground
Initial Location [m]: [-480, 0, 0.6]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 25
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3

Output:
  File: hmmwv_accel.csv
  Rate [Hz]: 500

Integrator:
  Mode: fast
