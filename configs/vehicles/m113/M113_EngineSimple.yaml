# M113 Simple Engine: the numbers of Chrono's M113/powertrain/M113_EngineSimple.json
# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py.
Name: M113 Simple Engine
Type: Engine
Template: EngineSimple
Maximum Engine Torque: 610.12
Maximum Engine Power: 156597
Maximum Engine Speed: 550
