#!/usr/bin/env python3
"""Batch convergence runs: every combination of dp x hdp x formulation of one case, with their accuracy
and cost.

usage: convergence.py CASE.xml --dp 0.03 0.015 [--hdp 2.0 1.5] --formulations std adv [--jobs N]
                      [--backend cpu|cuda] [--threads N] [--set key=value ...] [--shoal build/shoal]
                      [--progress-every S] -o DIR
Each run goes to DIR/<form>_dp<dp>_hdp<hdp>/ through `shoal run --set ...`; a run whose run.json says
"finished" is not run again, and one that stopped half-way (interrupted, killed, cut by a time limit) goes on
from its checkpoint (`shoal run --restart`), so an interrupted batch resumes without losing simulated time.
SIGINT or SIGTERM to the batch stops its runs cleanly (each writes its checkpoint). A progress line counts runs
done and the ETA, and every --progress-every seconds (60) each running run's own progress line is printed
(simulated time, steps/s, its ETA: shoal keeps it in RUN/progress.txt).
At the end DIR/results.csv and DIR/results.json hold one row per finished run, this command's and those earlier
commands into the same DIR left finished (kept_rows()): particles, steps, wall time,
particle-steps/s, machine and backend, and the case's accuracy metrics (metrics()). Formulation presets
live in tools/formulations.json.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import platform
import signal
import subprocess
import sys
import threading
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import shoal_output as so  # noqa: E402


def load_presets(path=os.path.join(HERE, "formulations.json")):
    with open(path) as f:
        presets = json.load(f)
    presets.pop("_comment", None)
    return presets


def run_name(form, dp, hdp):
    return f"{form}_dp{dp:g}" + (f"_hdp{hdp:g}" if hdp is not None else "")


def resumable(run_dir):
    """A run that has a checkpoint but did not finish: `shoal run --restart` goes on from it."""
    return os.path.exists(os.path.join(run_dir, "checkpoint.bin")) and not finished(run_dir)


def finished(run_dir):
    try:
        return so.run_info(run_dir).get("status") == "finished"
    except (OSError, ValueError):
        return False


def kept_rows(out, case, names):
    """Rows of DIR/results.json from earlier commands on the same case whose runs are not among `names` (this
    command's) and still finished: a batch grown by several commands (another h/dp, another formulation) keeps
    every finished run in its results, and a command stopped before any run ended removes none."""
    try:
        with open(os.path.join(out, "results.json")) as f:
            old = json.load(f)
    except (OSError, ValueError):
        return []
    if os.path.abspath(old.get("case", "")) != os.path.abspath(case):
        return []
    return [r for r in old.get("runs", []) if r.get("run") not in names and finished(os.path.join(out, r["run"]))]


def progress_lines(run_dirs):
    """The latest progress line of each running run (shoal keeps it in RUN/progress.txt, also when quiet)."""
    lines = []
    for d in sorted(run_dirs):
        try:
            with open(os.path.join(d, "progress.txt")) as f:
                line = f.readline().strip()
        except OSError:
            line = ""
        lines.append(f"  {os.path.basename(d)}: {line or 'starting'}")
    return lines


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{platform.node()} ({cpu}, {os.cpu_count()} cores)"


# ---- metrics --------------------------------------------------------------------------------------

def piston_metrics(run_dir, case_path, x_ref=6.5):
    """Wave height and phase error at x_ref against second-order theory, and the height decay along the
    tank (waves.py's analysis: zero up-crossings after the ramp and the arrival of the train)."""
    import waves
    wave, ramp, gauges, wall, damped = waves.case_info(case_path)
    out = {}
    heights = []
    for name, x in sorted(gauges.items(), key=lambda kv: kv[1]):
        path = os.path.join(run_dir, "gauges", name + ".csv")
        if not os.path.exists(path):
            continue
        _, data = waves.read_csv(path)
        t, eta = data[:, 0], data[:, 1] - data[0, 1]
        arrive = wave.start + ramp + x / wave.cg + wave.T
        back = math.inf if damped else wave.start + ramp + (2 * wall - x) / wave.cg
        r = waves.analyse(t, eta, wave, x, (arrive, min(t[-1], back)))
        if r is None:
            continue
        heights.append((x, r["H"]))
        if abs(x - x_ref) < 1e-9:
            out["H_error"] = r["H"] / wave.H - 1
            out["phase_error_deg"] = r["phase_deg"]
    if len(heights) >= 2:
        out["height_decay"] = heights[-1][1] / heights[0][1]
    return out


def still_water_metrics(run_dir):
    """Mean |p - rho0 g (H - z)| / (rho0 g H) over interior fluid particles of the last output step."""
    info = so.run_info(run_dir)
    c = info["constants"]
    f = so.read_frame(so.frames(run_dir)[-1][1])
    fluid = f["type"] == 0
    z = f["position"][fluid, 2]
    x = f["position"][fluid, 0]
    H = z.max() + 0.5 * c["dp"]
    band = 2 * c["h"]
    g = 9.81
    m = (z < H - band) & (z > band) & (x > x.min() + band) & (x < x.max() - band)
    if not m.any():
        return {}
    p = f["pressure"][fluid][m]
    return {"hydrostatic_error": float(np.mean(np.abs(p - c["rho0"] * g * (H - z[m]))) / (c["rho0"] * g * H))}


def dam_break_metrics(run_dir, shift=0.2):
    """Worst and RMS surge-front error |dZ| against Koshizuka & Oka (1996), T + shift (dambreak_front.py)."""
    import dambreak_front as dbf
    info = so.run_info(run_dir)
    dp = info["constants"]["dp"]
    ref = so.reference("dambreak2d_surge_front_DualSPHysics_EXP_KO1996.csv")
    T_ref, Z_ref = ref["T_t_sqrt_2g_over_a"], ref["Z_xfront_over_a"]
    d = []
    for t, path in so.frames(run_dir):
        T = t * math.sqrt(2 * 9.81)
        if T < T_ref[0] or T + shift > T_ref[-1]:
            continue
        fr = so.read_frame(path)
        d.append(dbf.front_x(fr["position"], fr["type"], 1.5 * dp) - np.interp(T + shift, T_ref, Z_ref))
    if not d:
        return {}
    d = np.array(d)
    return {"front_error_max": float(np.max(np.abs(d))), "front_error_rms": float(np.sqrt(np.mean(d ** 2)))}


def taylor_green_metrics(run_dir, case_path):
    """Kinetic-energy decay error at the last output against exp(-16 pi^2 nu t / L^2) (U = L = 1 field of the
    case's fluid box; tests/data/validation/theory/taylor_green_vortex.md) and the velocity L2 error against
    the analytical field u = -U e^{bt} cos(kx) sin(kz), w = U e^{bt} sin(kx) cos(kz), b = -8 pi^2 nu / L^2."""
    import xml.etree.ElementTree as ET
    fluid = ET.parse(case_path).getroot().find("geometry/fluid")
    lo = [float(v) for v in fluid.get("min").split()]
    hi = [float(v) for v in fluid.get("max").split()]
    x0, z0 = lo[0], lo[-1]
    length = hi[0] - lo[0]
    amp = float(fluid.get("amplitude"))
    nu = so.run_info(run_dir)["formulation"]["visco"]
    frames = so.frames(run_dir)
    t, path = frames[-1]
    first, last = so.read_frame(frames[0][1]), so.read_frame(path)
    e0 = 0.5 * np.sum(np.sum(first["velocity"] ** 2, axis=1))
    e = 0.5 * np.sum(np.sum(last["velocity"] ** 2, axis=1))
    k = 2 * math.pi / length
    decay = math.exp(-8 * math.pi ** 2 * nu * t / length ** 2)
    x, z = last["position"][:, 0] - x0, last["position"][:, 2] - z0
    u = -amp * decay * np.cos(k * x) * np.sin(k * z)
    w = amp * decay * np.sin(k * x) * np.cos(k * z)
    err = np.sqrt(np.mean((last["velocity"][:, 0] - u) ** 2 + (last["velocity"][:, 2] - w) ** 2))
    return {"t_end": float(t), "energy_decay_error": float((e / e0) / decay ** 2 - 1),
            "velocity_l2_error": float(err / (amp * decay))}


def divergence_metrics(run_dir):
    """RMS over output steps (after the first tenth of the run) of the solver's RMS div u and acoustic pressure
    (diagnostics.csv): what divergence cleaning changes."""
    path = os.path.join(run_dir, "diagnostics.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or "acoustic_pressure_rms_Pa" not in rows[0]:
        return {}
    t_end = float(rows[-1]["time_s"])
    late = [r for r in rows if float(r["time_s"]) >= 0.1 * t_end] or rows
    rms = lambda key: math.sqrt(sum(float(r[key]) ** 2 for r in late) / len(late))  # noqa: E731
    return {"div_u_rms": rms("div_u_rms_1_s"), "acoustic_pressure_rms": rms("acoustic_pressure_rms_Pa")}


def metrics(run_dir, case_path):
    out = divergence_metrics(run_dir)
    out.update(case_metrics(run_dir, case_path))
    return out


def case_metrics(run_dir, case_path):
    import xml.etree.ElementTree as ET
    root = ET.parse(case_path).getroot()
    if root.find("motions/piston") is not None:
        return piston_metrics(run_dir, case_path)
    name = (root.get("name") or "").lower()
    if "dambreak" in name and root.get("dim") == "2":
        return dam_break_metrics(run_dir)
    if "stillwater" in name:
        return still_water_metrics(run_dir)
    fluid = root.find("geometry/fluid")
    if fluid is not None and fluid.get("field") == "taylorgreen":
        return taylor_green_metrics(run_dir, case_path)
    return {}


def collect(run_dir, case_path, form, dp, hdp):
    info = so.run_info(run_dir)
    row = {"run": os.path.basename(run_dir), "formulation": form, "dp": dp, "hdp": info["constants"]["hdp"],
           "particles": info["counts"]["particles_initial"], "steps": info["timing"]["steps"],
           "wall_s": info["timing"]["wall_s"], "particle_steps_per_s": info["timing"]["particle_steps_per_s"],
           "backend": info["backend"], "machine": info.get("machine", ""), "commit": info.get("git_commit", ""),
           "status": info["status"]}
    row.update(metrics(run_dir, case_path))
    return row


# ---- the batch ------------------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--dp", type=float, nargs="+", required=True)
    ap.add_argument("--hdp", type=float, nargs="+", default=[None])
    ap.add_argument("--formulations", nargs="+", default=["base"])
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--backend", choices=["cpu", "cuda"], default="cpu")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--shoal", default=os.path.join(HERE, "..", "build", "shoal"))
    ap.add_argument("--progress-every", type=float, default=60, metavar="S",
                    help="print each running run's latest progress line every S seconds (0: only when runs end)")
    ap.add_argument("-o", "--out", required=True)
    args = ap.parse_args(argv)

    presets = load_presets()
    for f in args.formulations:
        if f not in presets:
            ap.error(f"unknown formulation '{f}' (presets: {', '.join(presets)})")
        if "requires" in presets[f]:
            ap.error(f"formulation '{f}' needs {presets[f]['requires']}, not implemented yet")
    os.makedirs(args.out, exist_ok=True)
    combos = [(f, dp, hdp) for f in args.formulations for dp in args.dp for hdp in args.hdp]
    host = machine()

    def command(form, dp, hdp, run_dir):
        cmd = [args.shoal, "run", args.case, "-o", run_dir, "--quiet", "--backend", args.backend,
               "--set", f"dp={dp}"]
        if hdp is not None:
            cmd += ["--set", f"hdp={hdp}"]
        if args.threads:
            cmd += ["--threads", str(args.threads)]
        for k, v in presets[form]["set"].items():
            cmd += ["--set", f"{k}={v}"]
        for s in args.set:
            cmd += ["--set", s]
        # A run with a checkpoint goes on from it; anything else in its directory (a run that failed before its
        # first checkpoint) is replaced.
        cmd.append("--restart" if resumable(run_dir) else "--force")
        return cmd

    todo = [(c, os.path.join(args.out, run_name(*c))) for c in combos]
    pending = [(c, d) for c, d in todo if not finished(d)]
    resuming = sum(resumable(d) for _, d in pending)
    print(f"{len(todo)} runs, {len(todo) - len(pending)} already finished, {len(pending)} to run"
          + (f" ({resuming} from their checkpoints)" if resuming else ""))
    start, done = time.time(), 0
    running, stopping = {}, []  # running: process -> its run directory
    ended = threading.Event()

    def monitor():
        while not ended.wait(args.progress_every):
            for line in progress_lines(list(running.values())):
                print(line, flush=True)

    if args.progress_every > 0:
        threading.Thread(target=monitor, daemon=True).start()

    def stop(signum, _frame):  # pass the signal on: each run writes its checkpoint and exits 3
        stopping.append(signum)
        for p in list(running):
            p.send_signal(signal.SIGTERM)

    previous = {sig: signal.signal(sig, stop) for sig in (signal.SIGINT, signal.SIGTERM)}

    def one(item):
        (form, dp, hdp), run_dir = item
        if stopping:
            return item, subprocess.CompletedProcess([], 3, "", "not started: the batch was stopped")
        p = subprocess.Popen(command(form, dp, hdp, run_dir), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
        running[p] = run_dir
        out, err = p.communicate()
        running.pop(p, None)
        r = subprocess.CompletedProcess(p.args, p.returncode, out, err)
        if r.returncode == 0:
            info = so.run_info(run_dir)
            info["machine"] = host
            with open(os.path.join(run_dir, "run.json"), "w") as f:
                json.dump(info, f, indent=1)
        return item, r

    failed = []
    with cf.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for (combo, run_dir), r in pool.map(one, pending):
            done += 1
            el = time.time() - start
            eta = el / done * (len(pending) - done)
            status = ("ok" if r.returncode == 0 else "stopped (resumes from its checkpoint)" if r.returncode == 3
                      else f"FAILED (exit {r.returncode})")
            print(f"[{done}/{len(pending)}] {os.path.basename(run_dir)}: {status}; elapsed {el:.0f} s, ETA {eta:.0f} s",
                  flush=True)
            if r.returncode not in (0, 3):
                failed.append((run_dir, r.stderr.strip().splitlines()[-1:] or [""]))
    ended.set()
    for sig, handler in previous.items():
        signal.signal(sig, handler)
    rows = [collect(d, args.case, *c) for c, d in todo if finished(d)]
    rows += kept_rows(args.out, args.case, {os.path.basename(d) for _, d in todo})
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(os.path.join(args.out, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"case": os.path.abspath(args.case), "machine": host, "runs": rows}, f, indent=1)
    print(f"results: {os.path.join(args.out, 'results.csv')} ({len(rows)} runs)")
    for d, msg in failed:
        print(f"failed: {d}: {msg[0]}")
    unfinished = [d for _, d in todo if not finished(d)]
    if unfinished and not failed:
        print(f"{len(unfinished)} runs not finished; the same command goes on with them")
    return 1 if failed else 3 if unfinished else 0


if __name__ == "__main__":
    sys.exit(main())
