#!/usr/bin/env python3
"""Side-by-side scatter plots of one field of two or more runs at chosen times (matplotlib, 2D cases).

usage: compare_fields.py OUT.png --runs DIR[=LABEL] DIR[=LABEL] ... --times 0.15 0.75 1 [--field pressure]
                         [--clim LO HI] [--xlim LO HI] [--zlim LO HI]
Rows are runs, columns are times (the nearest output step to each). Only fluid particles are drawn; the
colour range is shared by all panels (default: the 2nd to 98th percentile over them).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shoal_output  # noqa: E402


def nearest_frame(run_dir, t):
    frames = shoal_output.frames(run_dir)
    times = np.array([f[0] for f in frames])
    i = int(np.argmin(np.abs(times - t)))
    return frames[i][0], shoal_output.read_frame(frames[i][1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("png")
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--times", type=float, nargs="+", required=True)
    ap.add_argument("--field", default="pressure")
    ap.add_argument("--clim", type=float, nargs=2)
    ap.add_argument("--xlim", type=float, nargs=2)
    ap.add_argument("--zlim", type=float, nargs=2)
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = [(r.split("=", 1) + [os.path.basename(r.rstrip("/"))])[:2] for r in args.runs]
    panels = []
    for run_dir, label in runs:
        row = []
        for t in args.times:
            tt, f = nearest_frame(run_dir, t)
            fluid = f["type"] == 0
            value = f[args.field] if f[args.field].ndim == 1 else np.linalg.norm(f[args.field], axis=1)
            row.append((tt, f["position"][fluid], value[fluid]))
        panels.append((label, row))
    values = np.concatenate([p[2] for _, row in panels for p in row])
    lo, hi = args.clim if args.clim else np.percentile(values, [2, 98])
    fig, axes = plt.subplots(len(panels), len(args.times), figsize=(4.2 * len(args.times), 2.6 * len(panels)),
                             squeeze=False, constrained_layout=True)
    for r, (label, row) in enumerate(panels):
        for c, (tt, pos, val) in enumerate(row):
            ax = axes[r][c]
            sc = ax.scatter(pos[:, 0], pos[:, 2], c=val, s=2, vmin=lo, vmax=hi, cmap="viridis", linewidths=0)
            ax.set_aspect("equal")
            ax.set_title(f"{label}, t = {tt:.3g} s", fontsize=9)
            if args.xlim:
                ax.set_xlim(*args.xlim)
            if args.zlim:
                ax.set_ylim(*args.zlim)
    fig.colorbar(sc, ax=axes, shrink=0.8, label=args.field)
    fig.savefig(args.png, dpi=90)
    print(f"{args.png}: {len(panels)} runs x {len(args.times)} times, {args.field} in [{lo:.4g}, {hi:.4g}]")


if __name__ == "__main__":
    main()
