# `motive tire-rig` on the HMMWV's Fiala tire (configs/vehicles/hmmwv), in
# steady state: each slip held and averaged over the end of its hold, as a
# test rig measures (docs/cli.md), at three loads around the static wheel
# load (about 6 kN), and combined slip at 2, 4 and 8 degrees.
Name: HMMWV Fiala tire on the rig
Tire Input File: vehicles/hmmwv/HMMWV_FialaTire.yaml
Normal Loads [N]: [3000, 6000, 9000]
Forward Speed [m/s]: 10
Camber (deg): 0
Slip Ratio Sweep:
  From: -0.4
  To: 0.4
  Mode: step and hold
  Points: 41
  Step Time [s]: 0.1
  Hold Time [s]: 0.5
  Average Time [s]: 0.2
Slip Angle Sweep (deg):
  From: -15
  To: 15
  Mode: step and hold
  Points: 31
  Step Time [s]: 0.1
  Hold Time [s]: 0.5
  Average Time [s]: 0.2
Combined Slip Angles (deg): [2, 4, 8]
Tire Side: left
Settle Time [s]: 1.0
Step [s]: 1.0e-3
Output:
  File: hmmwv_fiala_rig.csv
  Report: hmmwv_fiala_rig.html
