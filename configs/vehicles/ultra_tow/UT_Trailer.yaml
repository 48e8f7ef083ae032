# Ultra Tow 40x48 utility trailer: Chrono::Vehicle's ultra_tow/UT_Trailer.json
# (release 9/10) numbers, written as Motive's own config.  One leaf-spring
# axle under a 50 kg frame, hitched by a ball joint; no brakes.
Name: Ultra Tow 40x48
Type: Trailer
Template: WheeledTrailer

Chassis:
  Input File: vehicles/ultra_tow/UT_Chassis.yaml

Connector:
  Input File: vehicles/ultra_tow/UT_Hitch.yaml

Axles:
  - Suspension Input File: vehicles/ultra_tow/UT_LeafspringAxle.yaml
    Suspension Location: [0, 0, -0.25]
    Left Wheel Input File: vehicles/ultra_tow/UT_Wheel.yaml
    Right Wheel Input File: vehicles/ultra_tow/UT_Wheel.yaml
