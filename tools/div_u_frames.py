#!/usr/bin/env python3
"""SPH velocity divergence recomputed from a 2D run's saved frames, split into interior and free-surface fluid.

usage: tools/div_u_frames.py RUN_DIR [--times 0.15 0.3 0.5 0.75 1.0] [--shepard 0.95]
div u_a = sum_b V_b (u_b - u_a) . grad_a W_ab over all neighbours (walls at rest), Wendland 2D; a fluid
particle is interior when its Shepard sum sum_b V_b W_ab (self included) exceeds --shepard. Prints the RMS
over all fluid, interior and surface particles at the frames nearest the given times: whether a change in
the solver's RMS div u (diagnostics.csv) comes from the bulk or from the cut support at the surface
(docs/validation.md, divergence cleaning at L/dx = 200). Neighbours and kernel: tools/sph_sums.py.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shoal_output as so  # noqa: E402
from sph_sums import pairs, self_weight_2d, wendland_2d  # noqa: E402


def div_u(x, u, vol, h):
    """SPH div u_a = sum_b V_b (u_b - u_a) . grad_a W_ab (Wendland 2D) and the Shepard sum of every particle."""
    i, j, d, r = pairs(x, 2 * h)
    w, grad_over_x = wendland_2d(r, h)  # grad_a W_ab = grad_over_x (x_a - x_b)
    div = np.bincount(i, vol[j] * ((u[j] - u[i]) * d).sum(1) * grad_over_x, len(x))
    shepard = np.bincount(i, vol[j] * w, len(x)) + vol * self_weight_2d(h)
    return div, shepard


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--times", type=float, nargs="+", default=[0.15, 0.3, 0.5, 0.75, 1.0])
    ap.add_argument("--shepard", type=float, default=0.95)
    a = ap.parse_args(argv)
    c = so.run_info(a.run)["constants"]
    h = c["h"]
    frames = so.frames(a.run)
    for want in a.times:
        t, path = min(frames, key=lambda f: abs(f[0] - want))
        f = so.read_frame(path)
        x, fl = f["position"][:, [0, 2]], f["type"] == 0
        u = np.where(fl[:, None], f["velocity"][:, [0, 2]], 0)
        vol = c["mass_fluid"] / f["density"]
        div, shepard = div_u(x, u, vol, h)
        inner = fl & (shepard > a.shepard)
        rms = lambda s: np.sqrt((div[s] ** 2).mean()) if s.any() else float("nan")  # noqa: E731
        print(f"t = {t:.3f} s: RMS div u all fluid {rms(fl):.4f} 1/s, interior ({inner.sum()}) {rms(inner):.4f}, "
              f"surface ({(fl & ~inner).sum()}) {rms(fl & ~inner):.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(so.run_tool(main))
