#!/usr/bin/env python3
"""Writes configs/vehicles/m113/: Motive's own M113 (single-pin track, simple
track driveline, simple engine and map transmission) with the numbers of
Chrono's M113 files, as YAML, so that a fresh checkout runs the M113 without
the shared data folder.  Visualization meshes are left out (display only).

    scripts/make_m113_configs.py ../shared/chrono-vehicle-data configs/vehicles/m113
"""
import json
import os
import re
import sys

FILES = {
    "vehicle/M113_Vehicle_SinglePin.json": "M113_Vehicle_SinglePin.yaml",
    "chassis/M113_Chassis.json": "M113_Chassis.yaml",
    "track_assembly/M113_TrackAssemblySinglePin_Left.json": "M113_TrackAssemblySinglePin_Left.yaml",
    "track_assembly/M113_TrackAssemblySinglePin_Right.json": "M113_TrackAssemblySinglePin_Right.yaml",
    "sprocket/M113_SprocketSinglePin_Left.json": "M113_SprocketSinglePin_Left.yaml",
    "sprocket/M113_SprocketSinglePin_Right.json": "M113_SprocketSinglePin_Right.yaml",
    "brake/M113_TrackBrakeSimple.json": "M113_TrackBrakeSimple.yaml",
    "idler/M113_DoubleIdler_Left.json": "M113_DoubleIdler_Left.yaml",
    "idler/M113_DoubleIdler_Right.json": "M113_DoubleIdler_Right.yaml",
    "idler_wheel/M113_DoubleIdlerWheel_Left.json": "M113_DoubleIdlerWheel_Left.yaml",
    "idler_wheel/M113_DoubleIdlerWheel_Right.json": "M113_DoubleIdlerWheel_Right.yaml",
    "suspension/M113_TranslationalDamperSuspension_Left.json": "M113_TranslationalDamperSuspension_Left.yaml",
    "suspension/M113_TranslationalDamperSuspension_Right.json": "M113_TranslationalDamperSuspension_Right.yaml",
    "road_wheel/M113_DoubleRoadWheel_Left.json": "M113_DoubleRoadWheel_Left.yaml",
    "road_wheel/M113_DoubleRoadWheel_Right.json": "M113_DoubleRoadWheel_Right.yaml",
    "track_shoe/M113_TrackShoeSinglePin.json": "M113_TrackShoeSinglePin.yaml",
    "driveline/M113_SimpleTrackDriveline.json": "M113_SimpleTrackDriveline.yaml",
    "powertrain/M113_EngineSimple.json": "M113_EngineSimple.yaml",
    "powertrain/M113_AutomaticTransmissionSimpleMap.json": "M113_AutomaticTransmissionSimpleMap.yaml",
}


def strip_comments(text):
    out = []
    for line in text.splitlines():
        in_string = False
        for i, ch in enumerate(line):
            if ch == '"' and (i == 0 or line[i - 1] != "\\"):
                in_string = not in_string
            if not in_string and line.startswith("//", i):
                line = line[:i]
                break
        out.append(line)
    return "\n".join(out)


def scalar(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v) if isinstance(v, float) else str(v)
    s = str(v)
    return json.dumps(s) if re.search(r"[:#\[\]{},]|^\s|\s$", s) or s == "" else s


def flow(v):
    if isinstance(v, list):
        return "[" + ", ".join(flow(x) for x in v) + "]"
    return scalar(v)


def emit(v, indent, lines):
    pad = "  " * indent
    if isinstance(v, dict):
        for k, x in v.items():
            if isinstance(x, dict):
                lines.append(f"{pad}{k}:")
                emit(x, indent + 1, lines)
            elif isinstance(x, list) and any(isinstance(e, dict) for e in x):
                lines.append(f"{pad}{k}:")
                for e in x:
                    sub = []
                    emit(e, indent + 2, sub)
                    sub[0] = pad + "  - " + sub[0].lstrip()
                    lines.extend(sub)
            else:
                lines.append(f"{pad}{k}: {flow(x)}")


def rename_inputs(v):
    if isinstance(v, dict):
        for k, x in list(v.items()):
            if k.endswith("Input File") and isinstance(x, str):
                v[k] = "vehicles/m113/" + FILES["/".join(x.split("/")[1:])]
            else:
                rename_inputs(x)
    elif isinstance(v, list):
        for x in v:
            rename_inputs(x)


# Motive's own keys in Motive's M113: the pin-gear friction of Chrono's SMC
# one-step law at a fixed 5e-4 s, the step of Chrono's M113 demo, instead of
# the step the scenario runs at (docs/plugins.md, step convergence)
MOTIVE_SPROCKET_KEYS = [
    "# Motive's opt-in: the SMC friction of Chrono's M113 demo (5e-4 s steps) at any step",
    "Tangential Displacement Time: 5.0e-4",
]


def main(corpus, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    for src, dst in FILES.items():
        with open(os.path.join(corpus, "M113", src)) as f:
            d = json.loads(strip_comments(f.read()))
        d.pop("Visualization", None)
        rename_inputs(d)
        lines = [f"# {d.get('Name', dst)}: the numbers of Chrono's M113/{src}",
                 "# (Chrono::Vehicle data, BSD-3); written by scripts/make_m113_configs.py."]
        emit(d, 0, lines)
        if d.get("Type") == "Sprocket":
            lines += MOTIVE_SPROCKET_KEYS
        with open(os.path.join(out_dir, dst), "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
