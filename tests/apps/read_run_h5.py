"""`motive run --output run.h5` read with h5py (issue 15): the channels equal
the CSV's values, the attributes read as text, the body and tire datasets
have one row per channel row.  Usage: read_run_h5.py MOTIVE CONFIGS DIR"""
import csv
import os
import subprocess
import sys

import h5py

motive, configs, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
h5, csv_path = os.path.join(out, "run.h5"), os.path.join(out, "run.csv")
scenario = os.path.join(configs, "scenarios", "hmmwv_dlc.yaml")
subprocess.run([motive, "run", scenario, "--data-root", configs, "--set", "Duration [s]=0.5",
                "--output", h5, "--csv", csv_path], check=True, capture_output=True)

with open(csv_path, newline="") as f:
    rows = list(csv.reader(f))
names, values = rows[0], rows[1:]
with h5py.File(h5, "r") as f:
    by_column = {f["channels"][n].attrs["csv_column"]: f["channels"][n] for n in f["channels"]}
    assert sorted(by_column) == sorted(names), (sorted(by_column), sorted(names))
    for c, name in enumerate(names):
        d = by_column[name]
        assert d.shape == (len(values),), (name, d.shape)
        for r, row in enumerate(values):
            assert float(row[c]) == d[r], (name, r, row[c], d[r])
        assert isinstance(d.attrs["unit"], str) and isinstance(d.attrs["description"], str)
    assert f["channels/t"].attrs["unit"] == "s"
    for body in f["bodies"]:
        assert f["bodies"][body]["position"].shape == (len(values), 3)
        assert f["bodies"][body]["orientation"].shape == (len(values), 4)
    for tire in f["tires"]:
        assert f["tires"][tire]["force"].shape == (len(values), 3)
    with open(scenario, encoding="utf-8") as s:
        assert f["metadata/scenario"].asstr()[()] == s.read()
    assert f["metadata"].attrs["motive_version"]
print("h5py read", len(values), "rows of", len(names), "channels")
