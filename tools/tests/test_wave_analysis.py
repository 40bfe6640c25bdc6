"""pytest for tools/wave_analysis.py: spectra, zero crossings and reflection on synthetic records whose answers
are known by construction, and the target seas against the C++ headers' published facts (SplitMix64's test
vector; the Hm0 and focus the components are built to have; the solitary wave's celerity)."""
import math
import os
import sys

import numpy as np
import pytest

TOOLS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, TOOLS)
import wave_analysis as wa  # noqa: E402
from wave_theory import wavenumber  # noqa: E402


def test_splitmix_test_vector():
    state, out = 1234567, []
    for _ in range(3):
        state, u = wa._splitmix(state)
        out.append(u)
    # the reference outputs 6457827717110365317, 3203168211198807973, 9817491932198370423, as doubles in [0, 1)
    for u, z in zip(out, (6457827717110365317, 3203168211198807973, 9817491932198370423)):
        assert u == (z >> 11) * 2.0 ** -53


def test_spectrum_of_two_sines_and_zero_crossings():
    t = np.arange(0, 100, 0.01)  # 100 s: both frequencies fall on bins
    eta = 0.03 * np.cos(2 * math.pi * 0.5 * t + 0.3) + 0.01 * np.sin(2 * math.pi * 1.2 * t)
    s = wa.sea_state(t, eta, smooth_hz=0)
    assert s["Hm0"] == pytest.approx(4 * math.sqrt((0.03 ** 2 + 0.01 ** 2) / 2), rel=1e-9)
    assert s["Tp"] == pytest.approx(2.0, rel=1e-9)
    assert s["Tm01"] == pytest.approx((0.03 ** 2 + 0.01 ** 2) / (0.03 ** 2 * 0.5 + 0.01 ** 2 * 1.2), rel=1e-9)
    z = wa.zero_crossing(t, 0.05 * np.sin(2 * math.pi * 0.25 * t))
    assert z["H1/3"] == pytest.approx(0.1, rel=1e-3)
    assert z["Tmean"] == pytest.approx(4.0, rel=1e-6)


def test_goda_suzuki_separates_incident_and_reflected():
    d, x1, x2 = 0.66, 2.0, 2.3
    t = np.arange(0, 200, 0.02)
    rng = np.random.default_rng(3)
    inc = ref = 0
    for f in np.arange(0.3, 1.4, 0.05):
        k = wavenumber(1 / f, d)
        a, p, q = 0.01, rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi)
        inc = inc + a * np.cos(k * np.array([[x1], [x2]]) - 2 * math.pi * f * t + p)
        ref = ref + 0.3 * a * np.cos(-k * np.array([[x1], [x2]]) - 2 * math.pi * f * t + q)
    r = wa.reflection(t, (inc + ref)[0], (inc + ref)[1], x1, x2, d)
    assert r["Kr"] == pytest.approx(0.3, rel=1e-6)


def test_target_seas():
    sea = wa.SpectralSea("irregular", tp=2, depth=0.66, hs=0.1, waves=32, fmin=0.25, fmax=1.5, seed=37)
    assert sea.target()["Hm0"] == pytest.approx(0.1, rel=1e-12)
    # one repetition (1/df = 25.6 s) of the linear sea at x = 2 m: its spectrum is the components'
    t = np.arange(0, 25.6, 0.02)
    s = wa.sea_state(t, sea.eta(2.0, t), band=(0.25, 1.5), smooth_hz=0)
    assert s["Hm0"] == pytest.approx(0.1, rel=1e-9)
    assert s["Tm01"] == pytest.approx(sea.target()["Tm01"], rel=1e-9)
    focus = wa.SpectralSea("focused", tp=1.5, depth=0.66, crest=0.05, waves=64, xfocus=3, tfocus=14)
    tt = np.arange(10, 18, 0.001)
    e = focus.eta(3.0, tt)
    assert e.max() == pytest.approx(0.05, rel=1e-9)
    assert tt[np.argmax(e)] == pytest.approx(14, abs=1e-3)
    sol = wa.Solitary(0.06, 0.3, start=0.2)
    assert sol.c == pytest.approx(math.sqrt(9.81 * 0.36))
    assert sol.eta(1.5, sol.arrival(1.5)) == pytest.approx(0.06)
