# Flat rigid ground for the straight-line acceleration scenarios: one box
# patch 1000 m along x by 40 m along y, its top face at z = 0, centred on
# the origin.
Name: Flat 1000 x 40
Type: Terrain
Template: RigidTerrain

Patches:
  - Location: [0, 0, 0]          # centre of the top face
    Orientation: [1, 0, 0, 0]
    Geometry:
      Dimensions: [1000, 40, 2]  # length, width, thickness below the top
    Contact Material:
      Coefficient of Friction: 0.9
      Coefficient of Restitution: 0.01
