# Issue 14: Chrono's Audi (EngineSimpleMap, AutomaticTransmissionSimpleMap,
# Pac02 tires, rear-wheel drive) on flat rigid ground in a straight line:
# braked 2 s, then half throttle, zero steering.  The vehicle files are
# Chrono's own: run with --data-root ../shared/chrono-vehicle-data (the
# terrain and driver resolve against Motive's configs/).
Name: Audi half throttle
Vehicle Input File: audi/json/audi_Vehicle.json
Tire Input File: audi/json/audi_Pac02Tire.json
Engine Input File: audi/json/audi_EngineSimpleMap.json
Transmission Input File: audi/json/audi_AutomaticTransmissionSimpleMap.json
Terrain Input File: terrain/flat_1km.yaml
Driver Input File: drivers/DataDriver_HalfThrottle.json

Initial Location [m]: [-480, 0, 0.2]   # settles at 0.17
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 10
Vehicle Step [s]: 1.0e-3

Output:
  File: audi_half_throttle.csv
  Rate [Hz]: 500

Integrator:
  Mode: fast
