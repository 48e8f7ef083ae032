# Trailer tire, TMeasy from its load index (Chrono's ultra_tow/UT_TMeasyTire.json).
Name: Trailer TMeasy Tire
Type: Tire
Template: TMeasyTire

Design:
  Unloaded Radius [m]: 0.16
  Mass [kg]: 2.0
  Inertia [kg.m2]: [0.1, 0.2, 0.1]
  Width [m]: 0.122
  Rim Radius [m]: 0.12

Coefficient of Friction: 0.8
Rolling Resistance Coefficient: 0.015
Vehicle Type: Passenger
Load Index: 10
Maximum Bearing Capacity [N]: 3000
