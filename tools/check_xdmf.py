#!/usr/bin/env python3
"""The XDMF output opens in a real reader: VTK's XDMF reader through pyvista, offscreen (EGL, no X).

usage: check_xdmf.py SHOAL_BINARY CASE.xml OUT_DIR [--png PATH]
Runs a short case, opens OUT_DIR/particles.xdmf with vtkXdmfReader, checks the time steps, the point
count and the attribute ranges against the HDF5 files, and renders a PNG coloured by pressure.
"""
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shoal_output as so  # noqa: E402


def main():
    shoal, case, out = sys.argv[1:4]
    png = sys.argv[sys.argv.index("--png") + 1] if "--png" in sys.argv else os.path.join(out, "render.png")
    extra = sys.argv[sys.argv.index("--set") + 1:] if "--set" in sys.argv else ["TimeMax=0.1", "TimeOut=0.05"]
    cmd = [shoal, "run", case, "-o", out, "--quiet", "--force"]
    for s in extra:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista as pv
    reader = pv.XdmfReader(os.path.join(os.path.abspath(out), "particles.xdmf"))
    times = list(reader.time_values)
    frames = so.frames(out)
    assert len(times) == len(frames), f"VTK sees {len(times)} steps, the index lists {len(frames)}"
    assert np.allclose(times, [t for t, _ in frames]), (times, frames)
    reader.set_active_time_value(times[-1])
    step = reader.read()
    # The fluid and the boundary are two blocks of each step, read from the same step file.
    # (VTK's reader names them fluid[k], boundary[k])
    names = [k.split("[")[0] for k in step.keys()]
    assert names == ["fluid", "boundary"], f"blocks {list(step.keys())}"
    step = {n: step[k] for n, k in zip(names, step.keys())} | {"all": step}
    last = so.read_frame(frames[-1][1])
    fluid_count = int((last["type"] == 0).sum())
    assert step["fluid"].n_points == fluid_count, (step["fluid"].n_points, fluid_count)
    assert set(np.unique(np.asarray(step["fluid"].point_data["type"]))) == {0}
    assert 0 not in set(np.unique(np.asarray(step["boundary"].point_data["type"])))
    mesh = step["all"].combine()
    assert mesh.n_points == len(last["id"]), (mesh.n_points, len(last["id"]))
    for name in ("id", "type", "velocity", "density", "pressure"):
        assert name in mesh.point_data, f"attribute {name} missing; has {list(mesh.point_data.keys())}"
    p = np.asarray(mesh.point_data["pressure"])
    assert np.isclose(p.min(), last["pressure"].min()) and np.isclose(p.max(), last["pressure"].max())
    assert np.allclose(np.asarray(mesh.points), last["position"], atol=1e-6)
    fluid_p = np.asarray(step["fluid"].point_data["pressure"])
    assert np.isclose(fluid_p.max(), last["pressure"][last["type"] == 0].max())
    pl = pv.Plotter(off_screen=True, window_size=(900, 600))
    pl.add_mesh(mesh, scalars="pressure", point_size=4, render_points_as_spheres=False, cmap="viridis")
    pl.view_xz()
    pl.screenshot(png)
    print(f"xdmf ok: {len(times)} steps, {mesh.n_points} points, pressure {p.min():.1f}..{p.max():.1f} Pa; {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
