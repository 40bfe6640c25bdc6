"""Neighbour pairs and the 2D Wendland kernel in numpy, for tools that recompute SPH sums from saved frames
(tools/div_u_frames.py, tools/ddt_residual.py). The solver's own kernel is include/shoal/physics/kernels.hpp;
this is the same formula, W(q) = a_D (1 + 2q)(1 - q/2)^4, a_D = 7/(4 pi h^2), for analysis only."""
import numpy as np


def pairs(x, rc):
    """All ordered pairs (i, j), i != j, closer than rc: indices, x_i - x_j and the distance (a cell grid)."""
    cell = np.floor((x - x.min(0)) / rc).astype(np.int64)
    nx = cell[:, 0].max() + 3
    key = (cell[:, 1] + 1) * nx + cell[:, 0] + 1
    order = np.argsort(key)
    sorted_keys = key[order]
    ii, jj = [], []
    for dz in (-1, 0, 1):
        for dx in (-1, 0, 1):
            nk = key + dz * nx + dx
            lo = np.searchsorted(sorted_keys, nk, "left")
            cnt = np.searchsorted(sorted_keys, nk, "right") - lo
            ii.append(np.repeat(np.arange(len(x)), cnt))
            jj.append(order[np.arange(cnt.sum()) + np.repeat(lo - np.cumsum(cnt) + cnt, cnt)])
    i, j = np.concatenate(ii), np.concatenate(jj)
    d = x[i] - x[j]
    r = np.sqrt((d ** 2).sum(1))
    keep = (r > 0) & (r < rc)
    return i[keep], j[keep], d[keep], r[keep]


def wendland_2d(r, h):
    """W and F = (1/r) dW/dr at distances r <= 2h (grad_a W_ab = F (x_a - x_b))."""
    a_d = 7 / (4 * np.pi * h * h)
    q = r / h
    return a_d * (1 + 2 * q) * (1 - q / 2) ** 4, -5 * a_d / h ** 2 * (1 - q / 2) ** 3


def self_weight_2d(h):
    """W(0)."""
    return 7 / (4 * np.pi * h * h)
