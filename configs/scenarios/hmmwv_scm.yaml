# Issue 6: the 4WD HMMWV on rigid cylinder tires over SCM deformable soil,
# a 50 m x 50 m patch at 5 cm (1000 x 1000 divisions), Kphi 2e6, Kc 0,
# n 1.1, c 0, phi 30 deg, Janosi K 0.01 m, elastic stiffness 2e8 Pa/m,
# damping 3e4 Pa s/m (terrain/scm_50x50.yaml).  Starts at (-20, -20, 0.7)
# rotated 45 deg about z; after 1 s the throttle ramps to 0.7 over 0.2 s,
# steering 0 for 2 s then 0.6 sin(2 pi (t - 2) / 6) (drivers/DataDriver_SCM.json).
# Threads of the soil: `motive run --threads N`, "Threads" in the terrain
# file, or the environment variable MOTIVE_SCM_THREADS (e.g. MOTIVE_SCM_THREADS=1).
Name: HMMWV on SCM soil
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: vehicles/hmmwv/HMMWV_RigidTire.yaml
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml
Terrain Input File: terrain/scm_50x50.yaml
Driver Input File: drivers/DataDriver_SCM.json

Initial Location [m]: [-20, -20, 0.7]
Initial Yaw (deg): 45
Initial Forward Speed [m/s]: 0

Duration [s]: 10
Vehicle Step [s]: 2.0e-3

Output:
  File: hmmwv_scm.csv
  Rate [Hz]: 50

Integrator:
  Mode: fast
