"""Reading a Shoal run directory: the XDMF index, the per-step HDF5 files, run.json and gauge CSVs."""
import json
import os
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def frames(run_dir):
    """List of (time, path to the step's HDF5 file), in output order, from particles.xdmf.

    A time step is a grid of the temporal collection: the fluid and boundary blocks of one step file (a spatial
    collection), or one grid of all particles (runs written before the blocks)."""
    root = ET.parse(os.path.join(run_dir, "particles.xdmf")).getroot()
    series = root.find("Domain/Grid")
    out = []
    for step in series.findall("Grid"):
        t = float(step.find("Time").get("Value"))
        item = next(d for d in step.iter("DataItem") if d.get("Format") == "HDF").text.strip()
        out.append((t, os.path.join(run_dir, item.split(":")[0])))
    return out


def read_frame(path):
    with h5py.File(path, "r") as f:
        return {k: np.array(f[k]) for k in ("position", "velocity", "density", "pressure", "type", "id")}


def run_info(run_dir):
    with open(os.path.join(run_dir, "run.json")) as f:
        return json.load(f)


def load_reference_csv(path):
    """A reference CSV (tests/data/validation): '#' comment lines, one header row, then numbers."""
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#") and l.strip()]
    header = lines[0].strip().split(",")
    data = np.array([[float(x) for x in l.strip().split(",")] for l in lines[1:]])
    return {name: data[:, i] for i, name in enumerate(header)}


def validation_dir():
    """The reference data kept in the project (tests/data/validation; its README names each file's origin)."""
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.normpath(os.path.join(here, "..", "tests", "data", "validation"))


def reference(name):
    """A reference CSV of tests/data/validation by file name; exits with one clear line when it is missing."""
    path = os.path.join(validation_dir(), name)
    try:
        return load_reference_csv(path)
    except OSError as e:
        raise SystemExit(f"error: cannot read the reference {path}: {e.strerror} "
                         "(it ships with the repository: restore it with git checkout)")


def run_tool(main):
    """Runs a tool's main(): a missing or unreadable file ends it with one line naming the file, not a traceback."""
    try:
        return main()
    except OSError as e:
        name = e.filename or "a file"
        raise SystemExit(f"error: {name}: {e.strerror or e} (is it a Shoal run directory, and did the run write it?)")
    except KeyError as e:
        raise SystemExit(f"error: an input lacks the field {e} (is it a Shoal run directory of this version?)")
