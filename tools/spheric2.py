#!/usr/bin/env python3
"""Gauges of a DamBreak3D run (SPHERIC Test 2, cases/DamBreak3D.xml) against the MARIN experiment.

usage: spheric2.py RUN_DIR [RUN_DIR ...] [--tmax 6] [--bin 0.01] [--walls] [--plot p.png]
Reference: Kleefsman et al. (2005), J. Comput. Phys. 206, 363-393; SPHERIC benchmark Test 2 (Issa & Violeau 2006):
pressures P1-P8 on the box and water heights H1-H4, raw at about 1 kHz
(tests/data/validation/dambreak3d_SPHERIC_Test2_Kleefsman2005_experiment.csv; the original file's columns
labelled H1 and H3 are the probes H3 and H1, and the copy's header names them by the probe, as it explains). Both series are averaged over bins of --bin seconds (10 ms: the
raw pressure is noisy and its single-sample spikes are not what a run of a few cm resolution can resolve) and
compared on the bins of [0, tmax]. Printed for each run and sensor: the RMS error over the bins, and for the
pressures the first impact peak (P1-P4 over t < 0.8 s; P5-P8, which are wet later, over t < 2.5 s) and its time
against the experiment's. A dry pressure gauge (nan: too little fluid at its point) reads 0 Pa, as a dry sensor does.
--walls compares the gauges P1w-P8w instead (the wall particles' pressure on the box's faces, of="walls").
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shoal_output as so  # noqa: E402

REFERENCE = "dambreak3d_SPHERIC_Test2_Kleefsman2005_experiment.csv"
HEIGHTS = ["H1", "H2", "H3", "H4"]
PRESSURES = [f"P{i}" for i in range(1, 9)]
PEAK_BEFORE = {**{p: 0.8 for p in PRESSURES[:4]}, **{p: 2.5 for p in PRESSURES[4:]}}


def experiment():
    """{sensor: (t, value)} of the experiment (the copy's column names are already the physical probes: its
    header says how the original file's H1 and H3 labels were swapped)."""
    ref = so.reference(REFERENCE)
    out = {p: (ref["t_s"], ref[p + "_Pa"]) for p in PRESSURES}
    out.update({h: (ref["t_s"], ref[h + "_m"]) for h in HEIGHTS})
    return out


def binned(t, v, width, tmax):
    """Bin centres and the mean of the finite samples in each bin of [0, tmax] (nan where a bin has none)."""
    edges = np.arange(0.0, tmax + 0.5 * width, width)
    centres = 0.5 * (edges[:-1] + edges[1:])
    idx = np.digitize(t, edges) - 1
    ok = np.isfinite(v) & (idx >= 0) & (idx < len(centres))
    total = np.bincount(idx[ok], weights=v[ok], minlength=len(centres))
    count = np.bincount(idx[ok], minlength=len(centres))
    with np.errstate(invalid="ignore", divide="ignore"):
        return centres, np.where(count > 0, total / np.maximum(count, 1), np.nan)


def read_run(run_dir, walls=False):
    """{sensor: (t, value)} of a run's gauges (dry pressure gauges read 0 Pa); walls: P1 from gauge P1w, ..."""
    out = {}
    for name in HEIGHTS + PRESSURES:
        path = os.path.join(run_dir, "gauges", name + ("w" if walls and name.startswith("P") else "") + ".csv")
        if not os.path.exists(path):
            raise SystemExit(f"error: {path} is missing: run cases/DamBreak3D.xml (it has the sensors' gauges)")
        g = so.load_reference_csv(path)
        if name.startswith("P"):
            out[name] = (g["time_s"], np.nan_to_num(g["pressure_Pa"], nan=0.0))
        else:
            out[name] = (g["time_s"], g["elevation_m"])
    return out


def compare(run, ref, width, tmax):
    """{sensor: dict(rms, peak, t_peak, ref_peak, ref_t_peak)} over the bins both series cover."""
    out = {}
    for name in HEIGHTS + PRESSURES:
        tc, a = binned(*run[name], width, tmax)
        _, b = binned(*ref[name], width, tmax)
        both = np.isfinite(a) & np.isfinite(b)
        r = {"rms": float(np.sqrt(np.mean((a[both] - b[both]) ** 2))) if both.any() else math.nan,
             "bins": int(both.sum())}
        if name in PEAK_BEFORE:
            w = both & (tc < PEAK_BEFORE[name])
            if w.any():
                r.update(peak=float(a[w].max()), t_peak=float(tc[w][np.argmax(a[w])]),
                         ref_peak=float(b[w].max()), ref_t_peak=float(tc[w][np.argmax(b[w])]))
        out[name] = r
    return out


def walls_of(run_dir):
    try:
        info = so.run_info(run_dir)
    except OSError:
        return "?", "?"
    return info.get("formulation", {}).get("boundary", "?"), info.get("constants", {}).get("dp", "?")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--tmax", type=float, default=6.0)
    ap.add_argument("--bin", type=float, default=0.01)
    ap.add_argument("--walls", action="store_true")
    ap.add_argument("--plot")
    a = ap.parse_args()
    ref = experiment()
    results = []
    for run in a.runs:
        data = read_run(run, a.walls)
        last = min(float(np.nanmax(data[n][0])) for n in data)
        tmax = min(a.tmax, last)
        results.append((run, data, compare(data, ref, a.bin, tmax), tmax))
    print(f"RMS error against the experiment over {a.bin * 1000:.0f} ms bins of [0, tmax] (heights in mm, pressures in kPa)")
    print("| run | walls | dp | tmax s | " + " | ".join(HEIGHTS) + " | " + " | ".join(PRESSURES) + " |")
    print("|---|---|---|---|" + "---|" * (len(HEIGHTS) + len(PRESSURES)))
    for run, _, c, tmax in results:
        walls, dp = walls_of(run)
        cells = [f"{1000 * c[h]['rms']:.1f}" for h in HEIGHTS] + [f"{c[p]['rms'] / 1000:.2f}" for p in PRESSURES]
        print(f"| {run} | {walls} | {dp} | {tmax:.2f} | " + " | ".join(cells) + " |")
    print("\nFirst impact peak (bin means, kPa) and its time (s): run / experiment")
    print("| run | " + " | ".join(PRESSURES) + " |")
    print("|---|" + "---|" * len(PRESSURES))
    for run, _, c, _ in results:
        cells = []
        for p in PRESSURES:
            r = c[p]
            cells.append(f"{r['peak'] / 1000:.2f} at {r['t_peak']:.3f} / {r['ref_peak'] / 1000:.2f} at {r['ref_t_peak']:.3f}"
                         if "peak" in r else "-")
        print(f"| {run} | " + " | ".join(cells) + " |")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        shown = ["H2", "H4", "P1", "P3", "P5", "P7"]  # the sensors Kleefsman et al. compared
        fig, axes = plt.subplots(3, 2, figsize=(11, 9), sharex=True)
        for ax, name in zip(axes.flat, shown):
            tc, b = binned(*ref[name], a.bin, a.tmax)
            scale = 1.0 if name.startswith("H") else 1e-3
            ax.plot(tc, b * scale, "k-", lw=1, label="experiment")
            for run, data, _, tmax in results:
                tr, v = binned(*data[name], a.bin, tmax)
                ax.plot(tr, v * scale, lw=1, label=os.path.basename(run.rstrip("/")))
            ax.set_title(name)
            ax.set_ylabel("m" if name.startswith("H") else "kPa")
        for ax in axes[-1]:
            ax.set_xlabel("t (s)")
        axes[0, 0].legend(fontsize=8)
        fig.savefig(a.plot, dpi=110, bbox_inches="tight")
    return 0


if __name__ == "__main__":
    sys.exit(so.run_tool(main))
