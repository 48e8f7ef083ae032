Name: Trailer wheel
Type: Wheel
Template: Wheel
Mass: 6.0
Inertia: [0.24, 0.42, 0.24]
