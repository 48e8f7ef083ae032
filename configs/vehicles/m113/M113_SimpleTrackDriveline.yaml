# M113 Simple Driveline: the numbers of Chrono's M113/driveline/M113_SimpleTrackDriveline.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 Simple Driveline
Type: TrackDriveline
Template: SimpleTrackDriveline
Differential Max Bias: 1.0
