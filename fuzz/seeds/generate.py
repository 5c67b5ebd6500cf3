#!/usr/bin/env python3
"""Writes the seed inputs of the config_loader, fmu_state and fmi_calls fuzz targets
(fuzz/seeds/<target>/). The byte layouts follow fuzz/logic/*.rs: rerun after changing them.
urdf_loader's seeds are the repository's models (copied by hand)."""
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent
KINDS = 8  # more than the packaged FMUs: the target takes the index modulo their number


def write(target, name, data):
    d = HERE / target
    d.mkdir(exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


# config_loader: every packaged configuration, and one that names an embedded URDF
configs = sorted(p for p in (REPO / "configs").glob("*.toml") if "\nmodel = " in p.read_text())
for p in configs:
    write("config_loader", p.name, p.read_text())
gpd = (REPO / "configs/GravityPD.toml").read_text().replace('"models/iiwa14.urdf"', '"fuzz.urdf"')
write("config_loader", "GravityPD_embedded_urdf.toml", gpd + "\n#--urdf--\n" + (REPO / "models/iiwa14.urdf").read_text())

# fmu_state: [kind, mode, steps, ...]; mode 0 raw bytes, 1 sealed payload, 2 edits of a real state
for k in range(KINDS):
    write("fmu_state", f"k{k}_exact", bytes([k, 2, 5]))
    write("fmu_state", f"k{k}_edit", bytes([k, 2, 20, 12, 0, 0, 0xFF, 40, 0, 2, 3]))
    write("fmu_state", f"k{k}_sealed", bytes([k, 1, 3]) + bytes(range(64)))
    write("fmu_state", f"k{k}_raw", bytes([k, 0, 0]) + b"tandem-state" + bytes(32))

# fmi_calls: [kind, guid byte, logging, ops...]
SETUP = [0, 0, 1, 0, 0, 0]
INIT = SETUP + [1, 2]
STEP = [5, 1, 3, 1]
GET_OUTPUTS = [9, 4, 3, 0, 0, 3, 1, 0, 3, 2, 0, 3, 3, 0, 0]
SAVE = [18, 2]
SERIALIZE = [21, 1, 0, 1]
DESERIALIZE = [21, 0, 0, 1]
RESTORE = [19, 1, 0]
FREE_TWICE = [25, 1]
for k in range(KINDS):
    head = [k, 1, 1]
    write("fmi_calls", f"k{k}_run", bytes(head + INIT + STEP * 10 + GET_OUTPUTS + [3, 4] + INIT + STEP * 3 + [25, 0]))
    write("fmi_calls", f"k{k}_state",
          bytes(head + INIT + STEP * 3 + SAVE + STEP * 3 + SERIALIZE + DESERIALIZE + RESTORE + STEP * 2 + FREE_TWICE))
    # misuse: a step before initialization, NULL arrays, NaN inputs, wild step sizes
    write("fmi_calls", f"k{k}_misuse",
          bytes(head + STEP + [9, 3, 3, 0, 0, 3, 1, 0, 0x30] + INIT + [10, 4, 3, 0, 0, 3, 1, 0, 3, 2, 0, 3, 3, 0, 0, 3, 4, 5, 3]
                + [5, 0, 3, 0, 5, 4, 0] + STEP * 2 + [20, 0] + [4, 2]))
