"""pytest for tools/convergence.py and tools/report.py: metrics against hand-computed values on synthetic
run directories, and an end-to-end two-run batch of a tiny case (needs the shoal binary: $SHOAL_BINARY or
build/shoal)."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.dirname(HERE)
ROOT = os.path.dirname(TOOLS)
sys.path.insert(0, TOOLS)
import convergence  # noqa: E402
import report  # noqa: E402
from wave_theory import RegularWave  # noqa: E402


def test_fitted_order_of_a_power_law():
    dps = [0.04, 0.02, 0.01]
    assert report.fit_order(dps, [2 * d ** 1.5 for d in dps]) == pytest.approx(1.5, abs=1e-9)
    assert report.fit_order([0.02], [0.1]) is None


def test_halving_cost_and_pareto():
    # error halves, time x8: halving the error costs exactly 8x
    assert report.halving_cost(0.1, 10, 0.05, 80) == pytest.approx(8.0)
    # error quartered for x8: halving costs sqrt(8)
    assert report.halving_cost(0.1, 10, 0.025, 80) == pytest.approx(math.sqrt(8))
    assert report.halving_cost(0.05, 10, 0.1, 80) is None  # no gain
    runs = [{"run": "a", "H_error": 0.1, "wall_s": 10}, {"run": "b", "H_error": -0.05, "wall_s": 80},
            {"run": "c", "H_error": 0.2, "wall_s": 90}]
    assert report.pareto(runs, "H_error") == {"a", "b"}


def study2_batch(tmp_path):
    """A synthetic h/dp study at one dp (the seed's study 2): two formulations, hand-picked errors and times."""
    def run(f, hdp, err, wall):
        return {"run": f"{f}_dp0.015_hdp{hdp:g}", "formulation": f, "dp": 0.015, "hdp": hdp, "particles": 49394,
                "steps": 1000, "wall_s": wall, "particle_steps_per_s": 1.0, "backend": "cpu (test)", "H_error": err}
    runs = [run("ncp", 2.0, -0.04, 400.0), run("ncp", 1.5, -0.02, 300.0), run("ncp", 1.3, -0.03, 250.0),
            run("ale", 2.0, -0.05, 320.0), run("ale", 1.3, -0.12, 200.0)]
    d = tmp_path / "study2"
    d.mkdir()
    (d / "results.json").write_text(json.dumps({"case": "cases/PistonWaves.xml", "machine": "test", "runs": runs}))
    return str(d), runs


def test_an_hdp_study_is_reported_at_equal_dp_and_never_as_a_refinement(tmp_path):
    d, runs = study2_batch(tmp_path)
    names = report.series_names(runs)
    assert names["ncp_dp0.015_hdp1.5"] == "ncp, h/dp 1.5" and names["ale_dp0.015_hdp2"] == "ale, h/dp 2"
    rows = report.hdp_effect(runs, "H_error")
    # largest h/dp first; factors against it: ncp 1.3 takes 250/400 of the time for 0.04/0.03 of the error
    assert [(r[0], r[2]) for r in rows] == [("ale", 2.0), ("ale", 1.3), ("ncp", 2.0), ("ncp", 1.5), ("ncp", 1.3)]
    assert rows[0][5] is None and rows[0][6] is None
    assert rows[4][5] == pytest.approx(250 / 400) and rows[4][6] == pytest.approx(0.04 / 0.03)
    assert rows[1][5] == pytest.approx(200 / 320) and rows[1][6] == pytest.approx(0.05 / 0.12)
    page = str(tmp_path / "page.md")
    assert report.main([d, "-o", page]) == 0
    text = open(page).read()
    assert "Effect of h/dp at the same dp" in text
    assert "fitted order in dp" not in text and "dp 0.015 → 0.015" not in text  # equal dp is no refinement
    # formulations compared at equal dp and h/dp: ncp against ale (the first name) at h/dp 2 and 1.3 only
    assert "| ncp | 0.015 | 2 | 1.25 | 0.80 |" in text and "| ncp | 0.015 | 1.3 | 1.25 | 0.25 |" in text
    assert "| ncp | 0.015 | 1.5 | " not in text.split("at the same dp and h/dp")[1]



def test_a_marked_section_is_replaced_and_the_prose_around_it_kept(tmp_path):
    d, runs = study2_batch(tmp_path)
    page = tmp_path / "page.md"
    page.write_text("# My page\n\nProse before.\n\n<!-- report:s2 begin -->\nold table\n<!-- report:s2 end -->\n\n"
                    "Prose after.\n")
    for _ in range(2):  # a second regeneration leaves the same page (nothing is appended or duplicated)
        assert report.main([d, "-o", str(page), "--section", "s2"]) == 0
        text = page.read_text()
        assert text.startswith("# My page\n\nProse before.\n") and text.endswith("\nProse after.\n")
        assert "old table" not in text and text.count("<!-- report:s2 begin -->") == 1
        assert text.count("Effect of h/dp at the same dp") == 1 and "ncp_dp0.015_hdp1.5" in text
        assert "# Accuracy against cost" not in text  # the page keeps its own title
    assert (tmp_path / "img" / "accuracy_cost_s2_0.png").exists() or "![" not in text
    # A page without the markers gets the section appended, with them.
    other = tmp_path / "other.md"
    other.write_text("# Other\n")
    assert report.main([d, "-o", str(other), "--section", "new"]) == 0
    text = other.read_text()
    assert text.startswith("# Other\n\n<!-- report:new begin -->\n") and text.endswith("<!-- report:new end -->\n")


def test_broken_section_markers_and_a_missing_page_are_refused(tmp_path, capsys):
    d, _ = study2_batch(tmp_path)
    page = tmp_path / "page.md"
    body = "# P\n\n<!-- report:s2 end -->\n<!-- report:s2 begin -->\n"
    page.write_text(body)
    assert report.main([d, "-o", str(page), "--section", "s2"]) == 2
    assert page.read_text() == body  # left as it was
    assert f"{page}:3: section 's2'" in capsys.readouterr().err
    assert report.main([d, "-o", str(tmp_path / "none.md"), "--section", "s2"]) == 2
    assert "cannot read the page" in capsys.readouterr().err
    assert report.main([d, "-o", str(page), "--section", "a b"]) == 2

def test_results_keep_the_finished_runs_of_earlier_commands(tmp_path):
    case = os.path.join(ROOT, "cases", "PistonWaves.xml")
    for name, status in (("a_dp0.015_hdp2", "finished"), ("b_dp0.015_hdp1.3", "running")):
        (tmp_path / name).mkdir()
        (tmp_path / name / "run.json").write_text(json.dumps({"status": status}))
    rows = [{"run": "a_dp0.015_hdp2", "H_error": 0.0}, {"run": "b_dp0.015_hdp1.3", "H_error": 0.1},
            {"run": "gone_dp0.03", "H_error": 0.2}]
    (tmp_path / "results.json").write_text(json.dumps({"case": case, "runs": rows}))
    # this command's own runs are collected afresh; of the others only those still finished on disk stay
    assert convergence.kept_rows(str(tmp_path), case, set()) == rows[:1]
    assert convergence.kept_rows(str(tmp_path), case, {"a_dp0.015_hdp2"}) == []
    assert convergence.kept_rows(str(tmp_path), os.path.join(ROOT, "cases", "StillWater2D.xml"), set()) == []


def write_run(d, case, gauges, dp=0.03, wall=100.0):
    os.makedirs(os.path.join(d, "gauges"), exist_ok=True)
    info = {"status": "finished", "case": case, "backend": "cpu (test)",
            "constants": {"dp": dp, "h": 1.7 * dp, "hdp": 1.7, "rho0": 1000},
            "counts": {"particles_initial": 1000}, "timing": {"steps": 10, "wall_s": wall, "particle_steps_per_s": 100}}
    with open(os.path.join(d, "run.json"), "w") as f:
        json.dump(info, f)
    for name, (t, eta) in gauges.items():
        with open(os.path.join(d, "gauges", name + ".csv"), "w") as f:
            f.write("time_s,eta_m\n")
            for a, b in zip(t, eta):
                f.write(f"{a},{b}\n")


def test_piston_metrics_on_synthetic_gauges(tmp_path):
    case = os.path.join(ROOT, "cases", "PistonWaves.xml")
    wave = RegularWave(0.15, 2.0, 0.66)
    t = np.arange(0, 30, 0.02)
    # Linear waves of known height at each gauge, at theory's phase; 0.6 m still-water level offset.
    heights = {"eta_x2": 0.15, "eta_x5": 0.145, "eta_x6": 0.14, "eta_x6.5": 0.135, "eta_x7": 0.133, "eta_x10": 0.12}
    xs = {"eta_x2": 2, "eta_x5": 5, "eta_x6": 6, "eta_x6.5": 6.5, "eta_x7": 7, "eta_x10": 10}
    gauges = {n: (t, 0.66 + 0.5 * H * np.cos(wave.k * xs[n] - wave.omega * t)) for n, H in heights.items()}
    for n in gauges:
        gauges[n][1][0] = 0.66  # the gauge is zeroed on its first (still-water) sample
    write_run(str(tmp_path), case, gauges)
    m = convergence.piston_metrics(str(tmp_path), case)
    assert m["H_error"] == pytest.approx(0.135 / 0.15 - 1, abs=2e-3)
    assert abs(m["phase_error_deg"]) < 2.0
    assert m["height_decay"] == pytest.approx(0.12 / 0.15, abs=2e-3)


def test_refuses_unknown_presets(tmp_path):
    with pytest.raises(SystemExit):
        convergence.main([os.path.join(ROOT, "cases", "StillWater2D.xml"), "--dp", "0.05", "--formulations",
                          "adv-ale-typo", "-o", str(tmp_path)])


def test_every_preset_names_only_known_parameters():
    # The presets are --set overrides: each key must be a parameter of `shoal params` (ALE and NC pressure
    # included, now that they exist), so that a batch does not fail on its first run.
    keys = set(subprocess.run([shoal_binary(), "params"], capture_output=True, text=True).stdout.split()) \
        if shoal_binary() else None
    if keys is None:
        pytest.skip("no shoal binary")
    for name, preset in convergence.load_presets().items():
        for k in preset.get("set", {}):
            assert k in keys, f"preset {name}: unknown parameter {k}"


def shoal_binary():
    b = os.environ.get("SHOAL_BINARY", os.path.join(ROOT, "build", "shoal"))
    return b if os.path.exists(b) else None


@pytest.mark.skipif(shoal_binary() is None, reason="no shoal binary (build first or set SHOAL_BINARY)")
def test_two_point_batch_resumes_and_reports(tmp_path):
    case = os.path.join(ROOT, "cases", "StillWater2D.xml")
    out = str(tmp_path / "batch")
    args = [case, "--dp", "0.05", "0.04", "--formulations", "base", "--set", "TimeMax=0.05", "--set", "TimeOut=0.025",
            "--threads", "1", "--shoal", shoal_binary(), "-o", out]
    assert convergence.main(args) == 0
    with open(os.path.join(out, "results.json")) as f:
        runs = json.load(f)["runs"]
    assert len(runs) == 2 and all(math.isfinite(r["hydrostatic_error"]) for r in runs)
    assert all(r["status"] == "finished" and r["particles"] > 0 for r in runs)
    # Quiet runs still keep their progress line (the batch prints it while they run); a finished one, its last.
    for r in runs:
        with open(os.path.join(out, r["run"], "progress.txt")) as f:
            assert f.read().startswith("finished: ")
    # Each row names the commit its binary was built from (stamped at build time, not at configure time).
    head = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    if head.returncode == 0 and os.path.realpath(shoal_binary()).startswith(os.path.realpath(ROOT) + os.sep):
        assert all(r["commit"].split("-")[0] == head.stdout.strip() for r in runs), (runs[0]["commit"], head.stdout)
    # A second call finds both finished and runs nothing.
    mtimes = [os.path.getmtime(os.path.join(out, r["run"], "run.json")) for r in runs]
    assert convergence.main(args) == 0
    assert mtimes == [os.path.getmtime(os.path.join(out, r["run"], "run.json")) for r in runs]
    page = str(tmp_path / "accuracy-cost.md")
    assert report.main([out, "-o", page]) == 0
    text = open(page).read()
    assert "fitted order in dp" in text and "base_dp0.04" in text
    assert os.path.exists(str(tmp_path / "img" / "accuracy_cost_0.png"))


@pytest.mark.skipif(shoal_binary() is None, reason="no shoal binary (build first or set SHOAL_BINARY)")
def test_a_run_killed_half_way_goes_on_from_its_checkpoint(tmp_path):
    case = os.path.join(ROOT, "cases", "StillWater2D.xml")
    out = tmp_path / "batch"
    run_dir = out / "base_dp0.05"
    # What a run killed at t = 0.025 s leaves: its files, a checkpoint, and a run.json that never said "finished".
    subprocess.run([shoal_binary(), "run", case, "-o", str(run_dir), "--quiet", "--set", "dp=0.05", "--set",
                    "TimeMax=0.025", "--set", "TimeOut=0.025", "--threads", "1"], check=True)
    info = json.loads((run_dir / "run.json").read_text())
    steps_before = info["timing"]["steps"]
    info["status"] = "running"
    (run_dir / "run.json").write_text(json.dumps(info))
    assert convergence.resumable(str(run_dir))
    args = [case, "--dp", "0.05", "--formulations", "base", "--set", "TimeMax=0.05", "--set", "TimeOut=0.025",
            "--threads", "1", "--shoal", shoal_binary(), "-o", str(out)]
    assert convergence.main(args) == 0
    info = json.loads((run_dir / "run.json").read_text())
    assert info["status"] == "finished" and info["timing"]["restarts"] == 1
    assert info["earlier_run"] == "killed"  # its run.json said "running": the run before was killed
    assert info["timing"]["simulated_time_s"] >= 0.05 and info["timing"]["steps"] > steps_before
    assert abs(info["timing"]["last_restart_time_s"] - 0.025) < 1e-3


def test_taylor_green_metrics_vanish_on_the_initial_field(tmp_path):
    """The shipped Taylor-Green case (20 x 20 particles) after its first steps (t = 7.5e-3 s): the metrics
    compare the particles with the same analytical field the solver starts from, so both errors are the
    SPH discretisation error of a few steps (measured 3e-3); a wrong sign, phase or period would be O(1)."""
    case = os.path.join(ROOT, "cases", "TaylorGreen2D.xml")
    out = str(tmp_path / "tg")
    args = [case, "--dp", "0.05", "--formulations", "case", "divclean", "--set", "TimeMax=0.001",
            "--set", "TimeOut=0.001", "--threads", "1", "--shoal", shoal_binary(), "-o", out]
    assert convergence.main(args) == 0
    with open(os.path.join(out, "results.json")) as f:
        runs = json.load(f)["runs"]
    assert len(runs) == 2
    for r in runs:
        assert abs(r["energy_decay_error"]) < 1e-2, r
        assert r["velocity_l2_error"] < 1e-2, r
        assert r["div_u_rms"] >= 0 and r["acoustic_pressure_rms"] > 0


def test_progress_lines_name_each_running_run(tmp_path):
    a, b = tmp_path / "adv_dp0.015", tmp_path / "std_dp0.015"
    a.mkdir()
    b.mkdir()
    (a / "progress.txt").write_text("t = 1.0000 / 14.0000 s   step 8500   9 steps/s   49394 particles   ETA 3h 1m\n")
    lines = convergence.progress_lines([str(b), str(a)])
    assert lines == ["  adv_dp0.015: t = 1.0000 / 14.0000 s   step 8500   9 steps/s   49394 particles   ETA 3h 1m",
                     "  std_dp0.015: starting"]
