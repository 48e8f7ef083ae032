# M113 Simple Map Transmission: the numbers of Chrono's M113/powertrain/M113_AutomaticTransmissionSimpleMap.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 Simple Map Transmission
Type: Transmission
Template: AutomaticTransmissionSimpleMap
Gear Box:
  Reverse Gear Ratio: -0.151
  Forward Gear Ratios: [0.24, 0.427, 0.685, 0.962]
  Shift Points Map RPM: [[750, 1500], [750, 1500], [750, 1500], [750, 1500]]
