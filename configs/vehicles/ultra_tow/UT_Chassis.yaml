# Trailer frame: one rigid body; its frame is the trailer frame, the hitch
# ball at the front connector (x forward, z up).
Name: Trailer chassis
Type: ChassisRear
Template: RigidChassisRear

Components:
  - Centroidal Frame:
      Location: [0, 0, 0]
      Orientation: [1, 0, 0, 0]
    Mass: 50
    Moments of Inertia: [2, 3, 10]
    Products of Inertia: [0, 0, 0]
    Void: false

Front Connector Location: [1.66, 0, -0.12]
