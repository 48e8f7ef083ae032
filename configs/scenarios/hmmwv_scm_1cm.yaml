# Issue 14, item 7: hmmwv_scm.yaml on a 1 cm grid (terrain/scm_50x50_1cm.yaml:
# 50 m x 50 m, 5000 x 5000 divisions, 25 million nodes of which only the
# touched ones are stored), where the soil, not the vehicle's kernel step, is
# the bulk of a step: the scenario of the two-thread speed-up
# (bench/scm_parallel.sh prints the 1- and 2-thread real-time factors).
# The 4WD HMMWV on rigid cylinder tires, soil as in hmmwv_scm.yaml (Kphi 2e6,
# Kc 0, n 1.1, c 0, phi 30 deg, Janosi K 0.01 m, elastic stiffness 2e8 Pa/m,
# damping 3e4 Pa s/m).  Starts at (-20, -20, 0.7) rotated 45 deg about z;
# after 1 s the throttle ramps to 0.7 over 0.2 s, steering 0 for 2 s then
# 0.6 sin(2 pi (t - 2) / 6) (drivers/DataDriver_SCM.json).
# Soil threads: `motive run --threads N`, "Threads" in the terrain file, or
# the environment variable MOTIVE_SCM_THREADS (e.g. MOTIVE_SCM_THREADS=1).
Name: HMMWV on SCM soil at 1 cm
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: vehicles/hmmwv/HMMWV_RigidTire.yaml
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml
Terrain Input File: terrain/scm_50x50_1cm.yaml
Driver Input File: drivers/DataDriver_SCM.json

Initial Location [m]: [-20, -20, 0.7]
Initial Yaw (deg): 45
Initial Forward Speed [m/s]: 0

Duration [s]: 10
Vehicle Step [s]: 2.0e-3

Output:
  File: hmmwv_scm_1cm.csv
  Rate [Hz]: 50

Integrator:
  Mode: fast
