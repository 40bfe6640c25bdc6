#!/bin/bash
# The seed's divergence-cleaning cost table: steps and time to completion of TaylorGreen2D, PatchTest2D,
# ImpingingJet2D and Sloshing2D with DivCleanKp = 0 and 10, at the paper's resolutions (nx = 100, L/dx = 200,
# D/dx = 60, dp = 0.01), through tools/convergence.py. Writes OUT/<case>/results.{csv,json} (particle files
# removed) and OUT/table.md.
# usage: bench/divclean_cost.sh OUT [cpu|cuda] [shoal binary]
set -euo pipefail
out=${1:?usage: bench/divclean_cost.sh OUT [cpu|cuda] [shoal]}
backend=${2:-cuda}
shoal=${3:-build/shoal}
py=${PYTHON:-python3}
mkdir -p "$out"
for c in "TaylorGreen2D 0.01" "PatchTest2D 0.01" "ImpingingJet2D 0.0016666666667" "Sloshing2D 0.01"; do
  set -- $c
  "$py" tools/convergence.py "cases/$1.xml" --dp "$2" --formulations nodivclean divclean --backend "$backend" \
    --shoal "$shoal" -o "$out/$1" > "$out/$1.log" 2>&1
  tail -n 1 "$out/$1.log"
done
"$py" - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
rows = ["| case | particles | steps off -> on | time off -> on (s) | RMS div u off -> on | acoustic p off -> on (Pa) | backend |",
        "|---|---|---|---|---|---|---|"]
for c in ["TaylorGreen2D", "PatchTest2D", "ImpingingJet2D", "Sloshing2D"]:
    runs = {r["formulation"]: r for r in json.load(open(os.path.join(out, c, "results.json")))["runs"]}
    a, b = runs["nodivclean"], runs["divclean"]
    rows.append(f"| {c} | {a['particles']} | {a['steps']} -> {b['steps']} | {a['wall_s']:.2f} -> {b['wall_s']:.2f} "
                f"({100 * (b['wall_s'] / a['wall_s'] - 1):+.0f} %) | {a['div_u_rms']:.4g} -> {b['div_u_rms']:.4g} | "
                f"{a['acoustic_pressure_rms']:.4g} -> {b['acoustic_pressure_rms']:.4g} | {a['backend'].split(':')[0]} |")
open(os.path.join(out, "table.md"), "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
PY
for d in "$out"/*/*/; do rm -rf "$d/particles" "$d/particles.xdmf"; done
