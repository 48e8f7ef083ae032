# Issue 14, item 5 (docs/braking.md): the 4WD HMMWV on TMeasy tires, straight
# on flat rigid ground (friction 0.9), from 17.5 m/s: full brakes (ramped in
# over the first 0.1 s) to the stop.  Files resolve against configs/.
Name: HMMWV braking from 17.5 m/s
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: drivers/DataDriver_Brake.json

# chassis frame at its ride height (about 0.57 m), 50 m into the 300 m patch
Initial Location [m]: [-100, 0, 0.57]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 17.5

Aerodynamic Drag:
  Drag Coefficient: 0.5
  Frontal Area [m2]: 5.0
  Air Density [kg/m3]: 1.2

Duration [s]: 9
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3

Output:
  File: hmmwv_brake.csv
  Rate [Hz]: 100

Integrator:
  Mode: fast
