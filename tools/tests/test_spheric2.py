"""pytest for tools/spheric2.py: a run whose gauges replay the experiment has no error and the experiment's peaks;
one shifted 0.1 s later has the peaks 0.1 s late and a clear error; a dry (nan) pressure gauge reads 0 Pa."""
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import spheric2  # noqa: E402


def fake_run(path, delay=0.0, dry_p8=False):
    """A run directory whose gauges are the experiment delayed by `delay` s, sampled every 1 ms to 6 s."""
    ref = spheric2.experiment()
    t = np.arange(0, 6.0, 1e-3)
    os.makedirs(os.path.join(path, "gauges"))
    with open(os.path.join(path, "run.json"), "w") as f:
        json.dump({"formulation": {"boundary": "mDBC"}, "constants": {"dp": 0.02}}, f)
    for name in spheric2.HEIGHTS + spheric2.PRESSURES:
        tr, v = ref[name]
        x = np.interp(t - delay, tr, v)
        with open(os.path.join(path, "gauges", name + ".csv"), "w") as f:
            if name.startswith("H"):
                f.write("time_s,elevation_m\n")
                f.writelines(f"{a:.6f},{b:.6f}\n" for a, b in zip(t, x))
            else:
                f.write("time_s,pressure_Pa,kernel_sum_1\n")
                f.writelines(f"{a:.6f},{'nan' if dry_p8 and name == 'P8' else f'{b:.3f}'},0.6\n" for a, b in zip(t, x))
    return spheric2.read_run(path)


def test_the_experiment_replayed_has_no_error(tmp_path):
    run = fake_run(str(tmp_path / "same"))
    c = spheric2.compare(run, spheric2.experiment(), 0.01, 6.0)
    for name in spheric2.HEIGHTS:
        assert c[name]["rms"] < 1e-3, name  # m: the binned 1 ms resampling of the same curve
    for name in spheric2.PRESSURES:
        assert c[name]["rms"] < 60, name  # Pa: against peaks of 2-11 kPa
        assert abs(c[name]["t_peak"] - c[name]["ref_t_peak"]) < 0.011, name
        assert abs(c[name]["peak"] - c[name]["ref_peak"]) < 0.05 * c[name]["ref_peak"], name


def test_a_late_run_has_late_peaks_and_an_error(tmp_path):
    run = fake_run(str(tmp_path / "late"), delay=0.1)
    c = spheric2.compare(run, spheric2.experiment(), 0.01, 6.0)
    assert abs(c["P1"]["t_peak"] - c["P1"]["ref_t_peak"] - 0.1) < 0.011
    assert c["P1"]["rms"] > 1000  # Pa: the front of P1 (0 to 10 kPa within 20 ms) is missed by 0.1 s
    assert c["H2"]["rms"] > 0.01  # m: H2 rises 0.2 m in a few tenths of a second


def test_a_dry_pressure_gauge_reads_zero(tmp_path):
    run = fake_run(str(tmp_path / "dry"), dry_p8=True)
    assert np.all(run["P8"][1] == 0.0)


def test_the_command_prints_both_tables(tmp_path):
    fake_run(str(tmp_path / "cli"))
    out = subprocess.run([sys.executable, os.path.join(os.path.dirname(HERE), "spheric2.py"), str(tmp_path / "cli"),
                          "--plot", str(tmp_path / "p.png")], capture_output=True, text=True, check=True).stdout
    assert "| mDBC | 0.02 | 6.00 |" in out
    assert "First impact peak" in out
    assert os.path.getsize(tmp_path / "p.png") > 10000
