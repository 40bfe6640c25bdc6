#!/usr/bin/env python3
"""Wave gauges of a run against second-order Stokes theory.

usage: waves.py RUN_DIR [--plot waves.png] [--t0 T] [--t1 T]
Reads the case (from run.json) for the piston's H, T, d and the elevation gauges' x, then per gauge:
mean wave height and period from zero up-crossings of eta = z_surface - z_surface(t=0) inside the analysis window
(after the ramp, once the wave train has arrived, before reflections from the end wall can return),
the phase of the first harmonic against theory, and the errors. Prints a table, writes a PNG.
"""
import argparse
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shoal_output as so  # noqa: E402
from wave_theory import RegularWave  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head, data = rows[0], np.array([[float(x) for x in r] for r in rows[1:] if r])
    return head, data


def case_info(case_path):
    root = ET.parse(case_path).getroot()
    p = root.find("motions/piston")
    if p is None:
        raise SystemExit(f"{case_path}: no <motions><piston> in the case")
    wave = RegularWave(float(p.get("height")), float(p.get("period")), float(p.get("depth")),
                       phase=float(p.get("phase", "0")) * math.pi, start=float(p.get("start", "0")))
    ramp = float(p.get("ramp", "0")) * wave.T
    gauges = {g.get("name"): float(g.get("x")) for g in root.findall("gauges/elevation")}
    # the far wall: a tank's end, or (a drawing, as shoal convert writes a DualSPHysics case) the farthest
    # boundary box's; the domain's end if neither
    ends = [float(t.get("max").split()[0]) for t in root.findall("geometry/tank")]
    ends += [float(b.get("max").split()[0]) for b in root.findall("geometry/drawing/box") if b.get("draw") == "bound"]
    wall = max(ends) if ends else float(root.find("geometry/domain").get("max").split()[0])
    damped = root.find("damping/zone") is not None
    return wave, ramp, gauges, wall, damped


def analyse(t, eta, wave, x, window):
    t0, t1 = window
    m = (t >= t0) & (t <= t1)
    tt, ee = t[m], eta[m]
    if len(tt) < 10:
        return None
    ups = [tt[i] - ee[i] * (tt[i + 1] - tt[i]) / (ee[i + 1] - ee[i])
           for i in range(len(ee) - 1) if ee[i] < 0 <= ee[i + 1]]
    heights, periods = [], []
    for a, b in zip(ups[:-1], ups[1:]):
        w = (tt >= a) & (tt < b)
        heights.append(ee[w].max() - ee[w].min())
        periods.append(b - a)
    if not heights:
        return None
    # First-harmonic phase: eta ~ A cos(omega t) + B sin(omega t); theory (H/2) cos(kx - omega t - phase).
    c, s = np.cos(wave.omega * (tt - wave.start)), np.sin(wave.omega * (tt - wave.start))
    A, B = np.linalg.lstsq(np.column_stack([c, s, np.ones_like(c)]), ee, rcond=None)[0][:2]
    phase_num = math.atan2(B, A)  # eta = R cos(omega t - phase_num)
    phase_th = wave.k * x - wave.phase
    dphi = (phase_num - phase_th + math.pi) % (2 * math.pi) - math.pi
    return {"waves": len(heights), "H": float(np.mean(heights)), "T": float(np.mean(periods)),
            "phase_deg": math.degrees(dphi), "window": (t0, t1)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--plot", default="")
    ap.add_argument("--t0", type=float, default=None, help="start of the analysis window (default: automatic)")
    ap.add_argument("--t1", type=float, default=None)
    args = ap.parse_args()
    info = so.run_info(args.run_dir)
    wave, ramp, gauges, wall, damped = case_info(info["case"])
    d = wave.d
    print(f"piston waves: H = {wave.H} m, T = {wave.T} s, d = {d} m; L = {wave.L:.3f} m, c_g = {wave.cg:.3f} m/s; "
          f"dp = {info['constants']['dp']} m (H/dp = {wave.H / info['constants']['dp']:.1f}), "
          f"{info['timing']['steps']} steps, {info['timing']['wall_s']:.0f} s wall")
    print(f"{'gauge':>10} {'x (m)':>6} {'window (s)':>13} {'waves':>5} {'H (m)':>7} {'H err':>7} {'T (s)':>6} "
          f"{'T err':>6} {'phase':>7}")
    results = {}
    series = {}
    for name, x in sorted(gauges.items(), key=lambda kv: kv[1]):
        path = os.path.join(args.run_dir, "gauges", name + ".csv")
        if not os.path.exists(path):
            continue
        _, data = read_csv(path)
        # The gauge is zeroed on its still-water reading at t = 0, as a laboratory gauge is (the kernel-sum
        # threshold places the surface about dp/4 above the top particle row).
        t, eta = data[:, 0], data[:, 1] - data[0, 1]
        series[name] = (x, t, eta)
        arrive = wave.start + ramp + x / wave.cg + wave.T
        # With a damping zone in front of the end wall the reflection is absorbed; without one, stop the
        # window when the wave reflected at the wall could be back at the gauge.
        back = math.inf if damped else wave.start + ramp + (2 * wall - x) / wave.cg
        window = (args.t0 if args.t0 is not None else arrive, args.t1 if args.t1 is not None else min(t[-1], back))
        r = analyse(t, eta, wave, x, window)
        if r is None:
            print(f"{name:>10} {x:6.2f}   (too short: window {window[0]:.1f}-{window[1]:.1f} s)")
            continue
        results[name] = (x, r)
        print(f"{name:>10} {x:6.2f} {r['window'][0]:6.1f}-{r['window'][1]:5.1f} {r['waves']:5d} {r['H']:7.4f} "
              f"{100 * (r['H'] / wave.H - 1):+6.1f}% {r['T']:6.3f} {100 * (r['T'] / wave.T - 1):+5.1f}% "
              f"{r['phase_deg']:+6.1f}°")
    xs = sorted((x, r["H"]) for x, r in results.values())
    if len(xs) >= 2:
        print(f"height decay H(x={xs[-1][0]:g})/H(x={xs[0][0]:g}) = {xs[-1][1] / xs[0][1]:.3f} "
              f"(DualSPHysics 5.4 at H/dp 5, x 10 m / 2 m: 0.926)")
    if args.plot and series:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(len(series), 1, figsize=(9, 1.8 * len(series)), sharex=True)
        axes = np.atleast_1d(axes)
        for ax, (name, (x, t, eta)) in zip(axes, sorted(series.items(), key=lambda kv: kv[1][0])):
            arrive = wave.start + ramp + x / wave.cg
            th = np.array([wave.eta(x, tt) if tt >= arrive else np.nan for tt in t])
            ax.plot(t, eta, "b-", lw=1, label="Shoal")
            if np.isfinite(th).any():  # a gauge the waves have not reached yet has no theory curve to show
                ax.plot(t, th, "k--", lw=1, label="Stokes 2nd order")
            ax.set_ylabel(f"η (m)\nx = {x:g} m")
            ax.grid(alpha=0.3)
            ax.legend(loc="upper left", fontsize=7)
        axes[-1].set_xlabel("t (s)")
        form = info.get("formulation", {})
        what = ", ".join(str(form[k]) for k in ("kernel", "viscosity", "density_diffusion", "shifting",
                                                  "step_algorithm", "boundary") if k in form)
        fig.suptitle(f"{info.get('name', 'run')}: H = {wave.H} m, T = {wave.T} s, d = {d} m; "
                     f"dp = {info['constants']['dp']} m (H/dp = {wave.H / info['constants']['dp']:.1f})\n{what}",
                     fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print("plot:", args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(so.run_tool(main))
