# Issue 12: the M113 (single-pin track, configs/vehicles/m113) on the
# hmmwv_scm soil (terrain/scm_50x50.yaml, 5 cm grid) at half throttle for
# 8 s; the shoes' ground pads are the soil's contact shapes (SCMTerrain
# takes the shapes whose contact mask includes the terrain's group: not the
# road wheels, not the shoes' wheel-side boxes).  Files resolve against
# configs/.  It sinks about 10 cm (Bekker's law gives 7.3 cm for the weight
# on the loaded shoes' pads, tests/tracks/test_tracked_scm.cpp) and crawls
# 2.3 m in the 8 s; 35-65 s wall on one core (bench/m113_scm.sh, noisy).
Name: M113 on SCM soil
Vehicle Input File: vehicles/m113/M113_Vehicle_SinglePin.yaml
Engine Input File: vehicles/m113/M113_EngineSimple.yaml
Transmission Input File: vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml
Terrain Input File: terrain/scm_50x50.yaml
Driver Input File: drivers/DataDriver_M113_HalfThrottle.json

Initial Location [m]: [-15, 0, 0.6]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

Duration [s]: 8
Vehicle Step [s]: 5.0e-4

Output:
  File: m113_scm.csv
  Rate [Hz]: 50

Integrator:
  Mode: fast
