# Chrono's HMMWV shafts transmission (HMMWV_AutomaticTransmissionShafts.yaml,
# the same numbers) with Motive's "Shift Duration": each shift passes from
# the old ratio to the new one in 0.3 s, as a powershift's inertia phase,
# instead of within one step (whose turbine impulse rolls the chassis).
Name: HMMWV Shafts Automatic Transmission, powershift
Type: Transmission
Template: AutomaticTransmissionShafts

Transmission Block Inertia: 10.5   # reacts on the chassis
Input Shaft Inertia: 0.3
Motorshaft Inertia: 0.5            # the engine's side
Driveshaft Inertia: 0.5            # the driveline's side

Torque Converter:
  Capacity Factor Map:
    - [0.00, 15.00]
    - [0.25, 15.00]
    - [0.50, 15.00]
    - [0.75, 16.00]
    - [0.90, 18.00]
    - [1.00, 35.00]
  Torque Ratio Map:
    - [0.00, 2.00]
    - [0.25, 1.80]
    - [0.50, 1.50]
    - [0.75, 1.15]
    - [1.00, 1.00]

Gear Box:
  Forward Gear Ratios: [0.2, 0.4, 0.8]
  Reverse Gear Ratio: -0.1
  Upshift RPM: 2500
  Downshift RPM: 1200
  Shift Latency: 1.0
  Shift Duration: 0.3   # s, Motive: the ratio's smooth passage at a shift
