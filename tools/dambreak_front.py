#!/usr/bin/env python3
"""Surge front of a 2D dam-break run against Koshizuka & Oka (1996) as shipped with DualSPHysics.

usage: dambreak_front.py RUN_DIR [--shift 0.2] [--plot front.png]
Front: the largest x of a fluid particle with >= 2 fluid neighbours within 1.5 dp (detached droplets do
not count). Z = x/a, T = t sqrt(2g/a), a = 1 m. --shift delays the simulation by dT for the experiment's
gate-removal delay (the validation README's customary 0.2).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shoal_output as so  # noqa: E402


def front_x(pos, types, radius):
    fluid = pos[types == 0]
    if len(fluid) == 0:
        return float("nan")
    cells = {}
    keys = np.floor(fluid / radius).astype(np.int64)
    for i, k in enumerate(map(tuple, keys)):
        cells.setdefault(k, []).append(i)
    order = np.argsort(-fluid[:, 0])
    for i in order:
        k = keys[i]
        n = 0
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in cells.get((k[0] + dx, k[1] + dy, k[2] + dz), ()):
                        if j != i and np.sum((fluid[j] - fluid[i]) ** 2) <= radius * radius:
                            n += 1
        if n >= 2:
            return fluid[i, 0]
    return float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--shift", type=float, default=0.2)
    ap.add_argument("--plot", default="")
    args = ap.parse_args()
    info = so.run_info(args.run_dir)
    dp = info["constants"]["dp"]
    g, a = 9.81, 1.0
    ref = so.reference("dambreak2d_surge_front_DualSPHysics_EXP_KO1996.csv")
    T_ref, Z_ref = ref["T_t_sqrt_2g_over_a"], ref["Z_xfront_over_a"]
    rows = []
    for t, path in so.frames(args.run_dir):
        T = t * np.sqrt(2 * g / a)
        if T < T_ref[0] or T + args.shift > T_ref[-1]:
            continue
        f = so.read_frame(path)
        z = front_x(f["position"], f["type"], 1.5 * dp) / a
        rows.append((T, z, np.interp(T + args.shift, T_ref, Z_ref), np.interp(T, T_ref, Z_ref)))
    if not rows:
        print("no output inside the reference's time range")
        return 1
    print(f"dam-break surge front, dp = {dp} m, against Koshizuka & Oka (DualSPHysics copy), shift dT = {args.shift}")
    print(f"{'T':>6} {'Z shoal':>8} {'Z ref':>8} {'dZ':>7}")
    for T, z, zr, _ in rows[:: max(1, len(rows) // 15)]:
        print(f"{T:6.3f} {z:8.3f} {zr:8.3f} {z - zr:+7.3f}")
    d = np.array([r[1] - r[2] for r in rows])
    lead = max(r[1] - r[3] for r in rows)
    print(f"worst |dZ| {np.max(np.abs(d)):.3f}, RMS {np.sqrt(np.mean(d ** 2)):.3f}; unshifted max lead {lead:.3f} "
          f"(DualSPHysics 5.4 at dp 0.01: 0.34); wall time {info['timing']['wall_s']:.1f} s")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        r = np.array(rows)
        plt.figure(figsize=(6, 4))
        plt.plot(T_ref, Z_ref, "ko", label="Koshizuka & Oka (1996)")
        plt.plot(r[:, 0] + args.shift, r[:, 1], "b-", label=f"Shoal dp={dp} (T + {args.shift})")
        plt.plot(r[:, 0], r[:, 1], "b:", label="Shoal, unshifted")
        plt.xlabel("T = t sqrt(2g/a)"); plt.ylabel("Z = x/a"); plt.legend(); plt.grid(alpha=0.3)
        plt.tight_layout(); plt.savefig(args.plot, dpi=120)
        print("plot:", args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(so.run_tool(main))
