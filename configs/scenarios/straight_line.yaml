# Issue 16: any wheeled vehicle in a straight line on flat rigid ground:
# settled braked 2 s, then half throttle and zero steering for 10 s.  The
# vehicle and its parts are set on the command line, e.g. for Chrono's UAZ
#   motive run configs/scenarios/straight_line.yaml \
#     --data-root ../shared/chrono-vehicle-data --data-root configs \
#     --set "Vehicle Input File=uaz/vehicle/UAZBUS_Vehicle.json" \
#     --set "Tire Input File=uaz/tire/UAZBUS_TMeasyTire.json" \
#     --set "Engine Input File=uaz/powertrain/UAZBUS_EngineSimpleMap.json" \
#     --set "Transmission Input File=uaz/powertrain/UAZBUS_AutomaticTransmissionSimpleMap.json"
# (`motive validate VEHICLE` lists the tire, engine and transmission files
# of the vehicle's folder that fit it) or a vehicle bundle alone
# (--set "Vehicle Input File=BUNDLE.json": its tire and powertrain).  The
# defaults are Motive's HMMWV.
Name: straight line
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml
# 1000 m x 40 m: a car at half throttle covers some 200 m in 10 s
Terrain Input File: terrain/flat_1km.yaml
# braking 1 to 2 s, then throttle 0.5 and steering 0
Driver Input File: drivers/DataDriver_HalfThrottle.json

# the chassis reference frame, dropped onto the ground (most corpus
# vehicles carry their wheel centres near z = 0 of that frame)
Initial Location [m]: [-480, 0, 0.7]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 12
Vehicle Step [s]: 2.0e-3

Output:
  File: straight_line.csv
  Rate [Hz]: 100

Integrator:
  Mode: fast
