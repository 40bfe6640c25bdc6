#!/usr/bin/env python3
"""Standard shifting on a free surface (issue 39): the table of docs/validation.md from a batch of runs.

usage: shifting_table.py BATCH_DIR [--case-piston cases/PistonWaves.xml]
BATCH_DIR holds still_NAME/ (StillWater2D to 10 s, a frame every second) and piston_NAME/ (PistonWaves) run
directories, NAME a configuration (tools/device/shifting_table.sh makes them). For each NAME: the mean
|p - rho0 g (H0 - z)| / (rho0 g H0) over the interior fluid (one support from the walls, the floor and the
surface) at 2 s and 10 s, with H0 the still-water depth at t = 0; the surface level (mean z of the topmost
particle of each dp-wide column, plus dp/2) against H0; and the wave height at x = 6.5 m against second-order
theory (the error of tools/convergence.py's piston metrics).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shoal_output as so  # noqa: E402


def at_time(run_dir, t):
    frames = so.frames(run_dir)
    times = np.array([f[0] for f in frames])
    k = int(np.argmin(np.abs(times - t)))
    return (frames[k][0], so.read_frame(frames[k][1])) if abs(times[k] - t) < 0.05 else (None, None)


def surface_level(x, z, dp):
    cols = np.floor(x / dp).astype(int)
    top = {}
    for c, zz in zip(cols, z):
        top[c] = max(top.get(c, -np.inf), zz)
    return float(np.mean(list(top.values()))) + 0.5 * dp


def still_metrics(run_dir):
    info = so.run_info(run_dir)
    c = info["constants"]
    dp, h, rho0, g = c["dp"], c["h"], c["rho0"], 9.81
    _, f0 = at_time(run_dir, 0)
    H0 = surface_level(f0["position"][f0["type"] == 0, 0], f0["position"][f0["type"] == 0, 2], dp)
    out = {"H0": H0, "status": info.get("status"), "t_end": info.get("summary", {}).get("time", None)}
    for t in (2, 10):
        tt, f = at_time(run_dir, t)
        if f is None:
            continue
        fl = f["type"] == 0
        x, z, p = f["position"][fl, 0], f["position"][fl, 2], f["pressure"][fl]
        band = 2 * h
        m = (z > band) & (z < H0 - band) & (x > x.min() + band) & (x < x.max() - band)
        out[f"err{t}"] = float(np.mean(np.abs(p[m] - rho0 * g * (H0 - z[m]))) / (rho0 * g * H0))
        out[f"level{t}"] = surface_level(x, z, dp) - H0
    return out


def piston_height_error(run_dir, case):
    import convergence
    r = convergence.piston_metrics(run_dir, case)
    return r.get("H_error")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("batch")
    ap.add_argument("--case-piston", default=os.path.join(os.path.dirname(__file__), "..", "cases", "PistonWaves.xml"))
    a = ap.parse_args()
    names = sorted({d.split("_", 1)[1] for d in os.listdir(a.batch) if d.startswith(("still_", "piston_"))})
    print("| configuration | hydrostatic error 2 s | 10 s | surface level 2 s (mm) | 10 s (mm) | wave height error at 6.5 m |")
    print("|---|---:|---:|---:|---:|---:|")
    for n in names:
        s, w = os.path.join(a.batch, "still_" + n), os.path.join(a.batch, "piston_" + n)
        m = still_metrics(s) if os.path.exists(os.path.join(s, "run.json")) else {}
        he = piston_height_error(w, a.case_piston) if os.path.exists(os.path.join(w, "run.json")) else None
        f = lambda k, scale=100, unit=" %": f"{m[k] * scale:.2f}{unit}" if k in m else "–"  # noqa: E731
        print(f"| {n} | {f('err2')} | {f('err10')} | {f('level2', 1000, '')} | {f('level10', 1000, '')} | "
              f"{'–' if he is None else f'{he * 100:+.1f} %'} |")


if __name__ == "__main__":
    main()
