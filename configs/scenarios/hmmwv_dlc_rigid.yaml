# The HMMWV double lane change of hmmwv_dlc.yaml on rigid cylinder tires in
# the kernel's smooth contact (RigidTire). Files resolve against
# configs/.
Name: HMMWV double lane change, rigid cylinder tires
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
Tire Input File: vehicles/hmmwv/HMMWV_RigidTire.yaml
Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts_Powershift.yaml
Terrain Input File: terrain/flat_300x20.yaml
Driver Input File: drivers/PathFollower_DLC.json

# chassis frame in the world, 5 m past the path's start, dropped onto the ground
Initial Location [m]: [-120, 0, 0.7]
Initial Yaw (deg): 0
Initial Forward Speed [m/s]: 0

# block style: a plain key with brackets ("Frontal Area [m2]") is not valid
# inside a YAML flow mapping {...}
Aerodynamic Drag:
  Drag Coefficient: 0.5
  Frontal Area [m2]: 5.0
  Air Density [kg/m3]: 1.2

Duration [s]: 20
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3   # substeps inside each vehicle step

Output:
  File: hmmwv_dlc_rigid.csv
  Rate [Hz]: 50

# one linearized iteration a step: the same trajectory as Newton iterations
# within 5 cm (tests/vehicles/test_hmmwv_dlc.cpp checks it), twice as fast
Integrator:
  Mode: fast
