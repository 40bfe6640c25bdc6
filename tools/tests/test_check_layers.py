"""tools/check_layers.py: the layering rule holds for src/, and a tree that breaks it is caught."""
import os
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL = os.path.join(ROOT, "tools", "check_layers.py")


def run(src):
    return subprocess.run([sys.executable, TOOL, str(src)], capture_output=True, text=True)


def write(base, rel, text):
    path = base / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def test_the_sources_follow_the_rule():
    r = run(os.path.join(ROOT, "src"))
    assert r.returncode == 0, r.stdout


def test_an_upward_include_and_a_cycle_between_siblings_are_caught(tmp_path):
    write(tmp_path, "solver/simulation.hpp", '#include "model/particles.hpp"\n')
    write(tmp_path, "model/particles.hpp", '#include "shoal/core/vec.hpp"\n')
    write(tmp_path, "output/writer.cpp", '#include "solver/simulation.hpp"\n#include "measure/gauges.hpp"\n')
    write(tmp_path, "measure/gauges.hpp", '#include "output/atomic_file.hpp"\n')
    r = run(tmp_path)
    assert r.returncode == 1
    assert 'output/writer.cpp:1: includes "solver/simulation.hpp": output is below solver' in r.stdout
    assert "measure includes output" in r.stdout and "output includes measure" in r.stdout
    assert not any(line.startswith("solver/") or line.startswith("model/") for line in r.stdout.splitlines())
