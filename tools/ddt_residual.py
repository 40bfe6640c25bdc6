#!/usr/bin/env python3
"""Fourtakas density-diffusion residual D_a on a saved 2D still-water frame, by rows below the surface.

usage: tools/ddt_residual.py RUN_DIR STEP [--delta 0.1]
Evaluates D_a = sum_b delta 2h c0 (rho_a - rho_b + rho^H_ab) V_b (x_ab . grad W)/(r^2 + 0.01 h^2) over fluid
neighbours (Wendland 2D, first-order rho^H_ab = rho0 |g| dz / c0^2) for DDT2 (a particle with a wall
neighbour gets none) and DDT3 (all fluid), and the density's deviation from the hydrostatic field of the
frame's surface level. Used for docs/stability.md ("The mismatch, measured"): a run made with
DensityDT=none shows the discrete rest state that the diffusion would act on. Neighbours and kernel:
tools/sph_sums.py.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shoal_output as so  # noqa: E402
from sph_sums import pairs, wendland_2d  # noqa: E402


def fourtakas_residual(x, rho, fluid, h, c0, rho0, vol, delta=0.1, g=9.81):
    """D_a of every particle (0 for walls) for DDT2 (inner fluid only) and DDT3 (all fluid), over fluid pairs."""
    i, j, d, r = pairs(x, 2 * h)
    _, grad_over_x = wendland_2d(r, h)
    fluid_pair = fluid[j]
    psi = rho[i] - rho[j] + rho0 * g * d[:, 1] / c0 ** 2
    term = delta * 2 * h * c0 * psi * vol[j] * grad_over_x * r * r / (r * r + 0.01 * h * h)
    d_full = np.where(fluid, np.bincount(i, term * fluid_pair, len(x)), 0)
    wall_nb = np.bincount(i, ~fluid_pair, len(x)) > 0
    d_inner = np.where(fluid & ~wall_nb, d_full, 0)
    return d_inner, d_full


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("step", type=int)
    ap.add_argument("--delta", type=float, default=0.1)
    ap.add_argument("--rows", type=int, default=20)
    a = ap.parse_args(argv)
    c = so.run_info(a.run)["constants"]
    f = so.read_frame(os.path.join(a.run, "particles", f"step_{a.step:04d}.h5"))
    x = f["position"][:, [0, 2]]
    rho, fl = f["density"], f["type"] == 0
    h, c0, rho0, dp, m, g = c["h"], c["c0"], c["rho0"], c["dp"], c["mass_fluid"], 9.81
    d_inner, d_full = fourtakas_residual(x, rho, fl, h, c0, rho0, m / rho, a.delta)
    z = x[:, 1]
    top = z[fl].max()
    rho_h = rho0 * (1 + rho0 * g * (top + dp / 2 - z) / c["B"]) ** (1 / c["gamma"])
    dev = rho - rho_h
    row = np.round((top - z) / dp).astype(int)
    print(f"frame {a.step}: {fl.sum()} fluid particles, surface row at z = {top:.4f} m")
    print("row below surface | mean rho - rho_H (kg/m3) | mean D_a DDT2 (kg/m3/s) | mean D_a DDT3")
    for k in range(a.rows):
        s = fl & (row == k)
        if s.any():
            print(f"{k:3d} | {dev[s].mean():+.3e} | {d_inner[s].mean():+.3e} | {d_full[s].mean():+.3e}")
    for name, dd in (("DDT2", d_inner), ("DDT3", d_full)):
        i = np.argmax(np.abs(dd) * fl)
        print(f"{name}: max |D_a| {abs(dd[i]):.3e} at x = {x[i, 0]:.3f}, z = {x[i, 1]:.3f} m")
    return 0


if __name__ == "__main__":
    sys.exit(so.run_tool(main))
