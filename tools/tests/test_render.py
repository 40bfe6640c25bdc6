"""pytest for tools/render.py on a real run of the shoal binary (SHOAL_BINARY): the picture colours the fluid
block alone, over the fluid's own range, and a wall particle's pressure never sets it (issue 38: in ParaView the
range was -3.4 to 79 kPa from a wall particle at the piston foot while the water spans 0-17 kPa)."""
import os
import subprocess
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import shoal_output as so  # noqa: E402

SHOAL = os.environ.get("SHOAL_BINARY")


@pytest.mark.skipif(not SHOAL, reason="needs SHOAL_BINARY (ctest sets it)")
def test_render_colours_the_fluid_over_its_own_range(tmp_path):
    run = tmp_path / "pw"
    subprocess.run([SHOAL, "run", os.path.join(HERE, "..", "..", "cases", "PistonWaves.xml"), "-o", str(run),
                    "--quiet", "--max-steps", "300", "--set", "TimeOut=0.02", "--threads", "1"], check=True)
    png = tmp_path / "p.png"
    env = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")
    out = subprocess.run([sys.executable, os.path.join(HERE, "..", "render.py"), str(run), str(png)], env=env,
                         check=True, capture_output=True, text=True).stdout
    assert png.stat().st_size > 10_000
    last = so.read_frame(so.frames(str(run))[-1][1])
    fluid = last["pressure"][last["type"] == 0]
    walls = last["pressure"][last["type"] != 0]
    lo, hi = np.percentile(fluid, [0.5, 99.5])
    words = out.split()
    shown = (float(words[-3]), float(words[-1]))
    assert np.allclose(shown, (lo, hi), rtol=1e-3), (out, lo, hi)
    assert f"{int(np.sum(last['type'] == 0))} fluid particles" in out
    assert walls.max() > hi  # the walls do hold pressures outside the range shown (so the test means something)
