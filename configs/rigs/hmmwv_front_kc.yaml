# `motive suspension-rig` on the HMMWV's front axle (configs/vehicles/hmmwv,
# so it runs without Chrono's data folder): the keys of a Chrono
# SuspensionTestRig file (the vehicle, the tested axle and steering, the
# ride height that puts the ground under the wheels, the travel limit) and
# Motive's sweeps.  Kinematics and compliance channels as CSV, the K&C
# plots as HTML (docs/cli.md, "motive suspension-rig").
Name: HMMWV front axle on the K&C rig
Type: SuspensionTestRig
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Test Axle Indices: [0]
Test Steering Indices: [0]
Initial Ride Height: 0.5
Displacement Limit: 0.1
Sweeps:
  Points: 21
  Move Time [s]: 0.1
  Hold Time [s]: 0.1
Lateral Force [N]: 4000
Longitudinal Force [N]: 4000
Aligning Moment [N m]: 400
Output:
  File: hmmwv_front_kc.csv
  Report: hmmwv_front_kc.html
