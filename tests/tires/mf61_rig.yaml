# MFTire on `motive tire-rig` (step and hold, steady state): Chrono's MF 6.1
# set at two loads, pure slips and combined slip at 4 degrees, mounted on the
# side it was measured on (TYRESIDE RIGHT), so that the rig's rows compare
# with scripts/mf61_reference.py at their measured slips (CTest
# mf_tire_rig_vs_reference).  Files resolve against Chrono's data folder.
Name: MF 6.1 set on the rig
Tire Input File: generic/tire/MagicFormula61_Parameters.json
Normal Loads [N]: [4000, 6752]
Forward Speed [m/s]: 10
Camber (deg): 0
Slip Ratio Sweep:
  From: -0.3
  To: 0.3
  Mode: step and hold
  Points: 7
  Step Time [s]: 0.1
  Hold Time [s]: 0.6
  Average Time [s]: 0.2
Slip Angle Sweep (deg):
  From: -10
  To: 10
  Mode: step and hold
  Points: 9
  Step Time [s]: 0.1
  Hold Time [s]: 0.6
  Average Time [s]: 0.2
Combined Slip Angles (deg): [4]
Tire Side: right
Settle Time [s]: 1.0
Step [s]: 1.0e-3
Output:
  File: mf61_rig.csv
