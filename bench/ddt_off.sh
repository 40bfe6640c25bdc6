#!/usr/bin/env bash
# "A term that is off costs nothing": DensityDT=none against a build whose source has no density-diffusion
# code at all, run alternately (ABAB) on the same machine; prints both and their ratio.
set -euo pipefail
build=${1:-build}
.venv/bin/cmake --build "$build" --target bench_forces bench_forces_without_ddt_code -j "$(nproc)" >/dev/null
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
a=(); b=()
for i in 1 2 3 4 5; do
  a+=("$("$build/bench/bench_forces" ddt-off | awk '{for (i = 1; i <= NF; i++) if ($i == "ms") print $(i - 1)}')")
  b+=("$("$build/bench/bench_forces_without_ddt_code" ddt-off | awk '{for (i = 1; i <= NF; i++) if ($i == "ms") print $(i - 1)}')")
done
printf 'DensityDT=none           : %s ms/step\n' "${a[*]}"
printf 'without any DDT code     : %s ms/step\n' "${b[*]}"
python3 -c "import sys; a=min(map(float,'${a[*]}'.split())); b=min(map(float,'${b[*]}'.split())); print(f'ratio none/stripped (best of each): {a/b:.3f}')"
