"""pytest for the frame diagnostics tools/div_u_frames.py, tools/ddt_residual.py and tools/sph_sums.py on synthetic particle sets
with known answers."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import ddt_residual  # noqa: E402
import div_u_frames  # noqa: E402
import sph_sums  # noqa: E402


def lattice(n, dp):
    g = (np.arange(n) + 0.5) * dp
    xx, zz = np.meshgrid(g, g, indexing="ij")
    return np.column_stack([xx.ravel(), zz.ravel()])


def test_pairs_match_brute_force():
    rng = np.random.default_rng(3)
    x = rng.uniform(0, 1, size=(300, 2))
    i, j, d, r = sph_sums.pairs(x, 0.12)
    got = set(zip(i.tolist(), j.tolist()))
    dist = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
    want = {(a, b) for a, b in zip(*np.nonzero((dist > 0) & (dist < 0.12)))}
    assert got == want
    assert np.allclose(r, np.sqrt((d ** 2).sum(1)))


def test_div_u_of_a_linear_field_in_the_interior():
    """u = (a x, b z) on a square lattice at h/dp = 2: interior div u = a + b to the kernel's lattice
    normalisation (sum of V x_ab (x) grad W = -I to ~1e-3 for Wendland at h/dp 2); the Shepard sum ~1 there,
    about half at the corner particle (a quarter support, but it sits dp/2 inside both edges)."""
    dp, h = 0.02, 0.04
    x = lattice(40, dp)
    u = np.column_stack([0.3 * x[:, 0], -0.1 * x[:, 1]])
    div, shepard = div_u_frames.div_u(x, u, np.full(len(x), dp * dp), h)
    inner = np.all((x > 3 * h) & (x < 40 * dp - 3 * h), axis=1)
    assert np.allclose(div[inner], 0.2, rtol=5e-3)
    assert np.allclose(shepard[inner], 1, atol=5e-3)
    corner = np.argmin(x.sum(1))
    assert 0.3 < shepard[corner] < 0.6  # a quarter support, plus the half-dp offset: 0.47


def test_fourtakas_residual_vanishes_on_the_hydrostatic_field_and_opposes_a_bump():
    """Fourtakas' D_a is zero, pair by pair, on rho = rho0 (1 + g (H - z) / c0^2) (its hydrostatic correction
    is exactly this linear profile); a density bump on one particle gives it D < 0 and its neighbours D > 0,
    with sum D V = 0 over all fluid (DDT3, no walls)."""
    dp, h, c0, rho0 = 0.025, 0.05, 40.0, 1000.0
    x = lattice(20, dp)
    rho = rho0 * (1 + 9.81 * (20 * dp - x[:, 1]) / c0 ** 2)
    fluid = np.ones(len(x), bool)
    vol = dp * dp * rho0 / rho
    d_inner, d_full = ddt_residual.fourtakas_residual(x, rho, fluid, h, c0, rho0, vol)
    assert np.abs(d_full).max() < 1e-9 * rho0
    k = 10 * 20 + 10
    rho[k] += 0.1
    d_inner, d_full = ddt_residual.fourtakas_residual(x, rho, fluid, h, c0, rho0, vol)
    assert d_full[k] < 0
    near = np.nonzero((np.sqrt(((x - x[k]) ** 2).sum(1)) < 2 * h) & (np.arange(len(x)) != k))[0]
    assert np.all(d_full[near] > 0)
    assert abs((d_full * vol).sum()) < 1e-9 * abs(d_full[k] * vol[k])
    assert np.array_equal(d_inner, d_full)  # no wall anywhere: DDT2 = DDT3


def test_ddt2_skips_particles_with_a_wall_neighbour():
    dp, h, c0, rho0 = 0.025, 0.05, 40.0, 1000.0
    x = lattice(12, dp)
    fluid = x[:, 1] > 2 * dp  # the two lowest rows are wall
    rng = np.random.default_rng(1)
    rho = rho0 + rng.normal(0, 0.05, len(x))
    d_inner, d_full = ddt_residual.fourtakas_residual(x, rho, fluid, h, c0, rho0, dp * dp * rho0 / rho)
    sees_wall = fluid & (x[:, 1] - 1.5 * dp < 2 * h - 1e-9)  # within 2h of the top wall row
    assert np.all(d_inner[sees_wall] == 0) and np.any(d_full[sees_wall] != 0)
    assert np.all(d_full[~fluid] == 0)
    assert np.array_equal(d_inner[fluid & ~sees_wall], d_full[fluid & ~sees_wall])
