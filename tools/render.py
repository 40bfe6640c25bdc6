#!/usr/bin/env python3
"""Render one output step of a run to PNG through VTK's XDMF reader (offscreen, no X server).

usage: render.py RUN_DIR OUT.png [--time T] [--field pressure] [--fluid-only]
"""
import argparse
import os

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("png")
    ap.add_argument("--time", type=float, default=None)
    ap.add_argument("--field", default="pressure")
    ap.add_argument("--clim", type=float, nargs=2, default=None, help="colour range of the fluid")
    args = ap.parse_args()
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista as pv
    reader = pv.XdmfReader(os.path.join(os.path.abspath(args.run_dir), "particles.xdmf"))
    times = np.array(reader.time_values)
    t = times[-1] if args.time is None else times[np.argmin(np.abs(times - args.time))]
    reader.set_active_time_value(t)
    mesh = reader.read()
    pl = pv.Plotter(off_screen=True, window_size=(1000, 650))
    kind = np.asarray(mesh.point_data["type"])
    fluid = mesh.extract_points(kind == 0, adjacent_cells=False)
    walls = mesh.extract_points(kind != 0, adjacent_cells=False)
    pl.add_mesh(walls, color="grey", point_size=3)
    pl.add_mesh(fluid, scalars=args.field, point_size=3, cmap="viridis", clim=args.clim,
                scalar_bar_args={"title": f"fluid {args.field}", "vertical": False})
    pl.add_text(f"t = {t:.2f} s", font_size=12)
    pl.view_xz()
    pl.camera.zoom(1.3)
    pl.screenshot(args.png)
    print(f"{args.png}: t = {t:.3f} s, {mesh.n_points} points")


if __name__ == "__main__":
    main()
