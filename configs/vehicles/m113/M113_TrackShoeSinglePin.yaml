# M113 SinglePin TrackShoe: the numbers of Chrono's M113/track_shoe/M113_TrackShoeSinglePin.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 SinglePin TrackShoe
Type: TrackShoe
Template: TrackShoeSinglePin
Shoe:
  Height: 0.06
  Pitch: 0.154
  Mass: 18.02
  Inertia: [0.22, 0.04, 0.25]
Guide Pin Center: [0.045, 0, 0.0375]
Contact:
  Cylinder Material:
    Coefficient of Friction: 0.8
    Coefficient of Restitution: 0.75
    Properties:
      Young Modulus: 1000000000.0
      Poisson Ratio: 0.3
    Coefficients:
      Normal Stiffness: 200000.0
      Normal Damping: 40.0
      Tangential Stiffness: 200000.0
      Tangential Damping: 20.0
  Cylinder Shape:
    Radius: 0.015
    Front Offset: 0.0535
    Rear Offset: -0.061
  Shoe Materials:
    - Coefficient of Friction: 0.8
      Coefficient of Restitution: 0.75
      Properties:
        Young Modulus: 10000000.0
        Poisson Ratio: 0.3
      Coefficients:
        Normal Stiffness: 200000.0
        Normal Damping: 40.0
        Tangential Stiffness: 200000.0
        Tangential Damping: 20.0
    - Coefficient of Friction: 0.8
      Coefficient of Restitution: 0.75
      Properties:
        Young Modulus: 10000000.0
        Poisson Ratio: 0.3
      Coefficients:
        Normal Stiffness: 200000.0
        Normal Damping: 40.0
        Tangential Stiffness: 200000.0
        Tangential Damping: 20.0
    - Coefficient of Friction: 0.8
      Coefficient of Restitution: 0.75
      Properties:
        Young Modulus: 10000000.0
        Poisson Ratio: 0.3
      Coefficients:
        Normal Stiffness: 200000.0
        Normal Damping: 40.0
        Tangential Stiffness: 200000.0
        Tangential Damping: 20.0
  Shoe Shapes:
    - Type: BOX
      Ground Contact: true
      Location: [0, 0, -0.015]
      Orientation: [1, 0, 0, 0]
      Dimensions: [0.11, 0.19, 0.03]
      Material Index: 0
    - Type: BOX
      Location: [0, 0, 0.015]
      Orientation: [1, 0, 0, 0]
      Dimensions: [0.1, 0.18, 0.03]
      Material Index: 1
    - Type: BOX
      Location: [0.045, 0, 0.0375]
      Orientation: [1, 0, 0, 0]
      Dimensions: [0.0284, 0.0114, 0.075]
      Material Index: 2
    - Type: BOX
      Ground Contact: true
      Location: [0, 0.16245, 0]
      Orientation: [1, 0, 0, 0]
      Dimensions: [0.1315, 0.0542, 0.02]
      Material Index: 0
    - Type: BOX
      Ground Contact: true
      Location: [0, -0.16245, 0]
      Orientation: [1, 0, 0, 0]
      Dimensions: [0.1315, 0.0542, 0.02]
      Material Index: 0
