# Issue 16: the 4WD HMMWV towing the Ultra Tow trailer (Motive's own configs,
# Chrono's numbers: configs/vehicles/hmmwv and configs/vehicles/ultra_tow),
# straight at half throttle on flat rigid ground, as Chrono's trailer demo
# pairs them (demo_VEH_TrailerJSON: HMMWV with ultra_tow/UT_Trailer.json).
# Files resolve against configs/.
Name: HMMWV with trailer, half throttle
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml
Trailer Input File: vehicles/ultra_tow/UT_Trailer.yaml
Trailer Tire Input File: vehicles/ultra_tow/UT_TMeasyTire.yaml
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml
Terrain Input File: terrain/flat_1km.yaml
Driver Input File: drivers/DataDriver_HalfThrottle.json

Initial Location [m]: [-480, 0, 0.6]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 10
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3

Output:
  File: hmmwv_trailer.csv
  Rate [Hz]: 100

Integrator:
  Mode: fast
