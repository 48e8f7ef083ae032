# M113 Simple Brake: the numbers of Chrono's M113/brake/M113_TrackBrakeSimple.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 Simple Brake
Type: TrackBrake
Template: TrackBrakeSimple
Maximum Torque: 10000
