#!/usr/bin/env python3
"""Render one output step of a run to PNG through VTK's XDMF reader (offscreen, no X server).

usage: render.py RUN_DIR OUT.png [--time T] [--field pressure] [--clim LO HI]

The fluid is coloured by the field over its own range (its 0.5 and 99.5 percentiles) (the boundary, drawn grey, would stretch it: a wall
particle at a piston's foot holds pressures the water never sees); the title names the case, dp, the
formulation and the time.
"""
import argparse
import os

import numpy as np


def blocks(mesh):
    """(fluid, boundary) of one step: the two blocks of the index, or split by type (runs before the blocks)."""
    named = {k.split("[")[0]: k for k in mesh.keys()} if hasattr(mesh, "keys") else {}  # VTK: "fluid[k]"
    if "fluid" in named:
        return mesh[named["fluid"]], mesh[named["boundary"]] if "boundary" in named else None
    if hasattr(mesh, "combine"):
        mesh = mesh.combine()
    kind = np.asarray(mesh.point_data["type"])
    return (mesh.extract_points(kind == 0, adjacent_cells=False),
            mesh.extract_points(kind != 0, adjacent_cells=False))


def title(run_dir):
    """Case, dp and formulation from run.json (the run directory's name when it cannot be read)."""
    try:
        import json
        with open(os.path.join(run_dir, "run.json")) as f:
            info = json.load(f)
        case = info.get("name") or os.path.basename(info.get("case", run_dir)).replace(".xml", "")
        dp = info.get("constants", {}).get("dp", "?")
        form = info.get("formulation", {})
        return f"{case}, dp {dp} m, {form.get('step_algorithm', '')}, {form.get('terms', '')}"
    except (OSError, ValueError, AttributeError):
        return os.path.basename(os.path.abspath(run_dir))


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
    fluid, walls = blocks(reader.read())
    box = (walls if walls is not None and walls.n_points else fluid).bounds
    aspect = (box[5] - box[4]) / max(box[1] - box[0], 1e-9)  # height / length of the tank
    pl = pv.Plotter(off_screen=True, window_size=(1000, int(min(650, max(330, 1000 * aspect + 200)))))
    if walls is not None and walls.n_points:
        pl.add_mesh(walls, color="grey", point_size=3)
    values = np.asarray(fluid.point_data[args.field])
    if values.ndim > 1:
        values = np.linalg.norm(values, axis=1)
        fluid.point_data[args.field + "_magnitude"] = values
        args.field += "_magnitude"
    # The range the fluid spans, less the 0.5 % at each end (one particle at a splash or a wall corner would
    # otherwise set it).
    clim = args.clim or [float(np.percentile(values, 0.5)), float(np.percentile(values, 99.5))]
    units = {"pressure": "Pa", "density": "kg/m^3", "velocity_magnitude": "m/s"}.get(args.field, "")
    pl.add_mesh(fluid, scalars=args.field, point_size=3, cmap="viridis", clim=clim,
                scalar_bar_args={"title": f"fluid {args.field} ({units})" if units else f"fluid {args.field}",
                                 "vertical": False, "position_x": 0.25, "position_y": 0.03, "width": 0.5,
                                 "fmt": "%.3g"})
    pl.add_text(f"{title(args.run_dir)}   t = {t:.2f} s", font_size=11)
    pl.view_xz()
    # A parallel view that the tank fills (half its length over the window's aspect, or half its height).
    w, h = pl.window_size
    pl.enable_parallel_projection()
    pl.camera.parallel_scale = 1.12 * max((box[5] - box[4]) / 2, (box[1] - box[0]) / 2 * h / w)
    pl.screenshot(args.png)
    print(f"{args.png}: t = {t:.3f} s, {fluid.n_points} fluid particles, {args.field} {clim[0]:.4g} .. {clim[1]:.4g}")


if __name__ == "__main__":
    main()
