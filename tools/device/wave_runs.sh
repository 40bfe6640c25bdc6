#!/bin/bash
# On the GPU machine: the wave cases of issue 37 at their validation resolutions, side by side on the card, then
# (in what is left of DEADLINE) the racecheck step of tools/device/sanitize_cuda.sh. Gauges, run.json and logs
# go to $OUT/<run>/; particle frames stay behind (TimeOut is set past TimeMax).
# usage: DEADLINE=S tools/device/wave_runs.sh [RUN...]   RUN: irregular, focused, solitary (default: all three)
set -u
start=$SECONDS
deadline=${DEADLINE:-560}
out=${OUT:-/tmp/wave_runs}
mkdir -p "$out"
cmake=cmake; [[ -x .venv/bin/cmake ]] && cmake=.venv/bin/cmake
xml=(-Dtinyxml2_DIR="$(realpath .carry/tinyxml2)/lib/x86_64-linux-gnu/cmake/tinyxml2")
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
"$cmake" -S . -B build-gpu -DCMAKE_BUILD_TYPE=Release -DSHOAL_CUDA=ON -DCMAKE_CUDA_ARCHITECTURES=90 \
  -DCMAKE_CUDA_FLAGS=-lineinfo -DSHOAL_MPI=OFF -DSHOAL_BUILD_BENCH=OFF "${xml[@]}" > "$out/configure.log" 2>&1 ||
  { tail -30 "$out/configure.log"; exit 1; }
"$cmake" --build build-gpu -j "$(nproc)" --target shoal test_cuda_backend > "$out/build.log" 2>&1 ||
  { grep -m20 -B2 -A8 error "$out/build.log"; exit 1; }
echo "wave_runs: built in $((SECONDS - start)) s"
runs=("$@"); [[ ${#runs[@]} -gt 0 ]] || runs=(irregular focused solitary)
declare -A cmd=(
  [irregular]="cases/IrregularWaves.xml --set dp=0.01 --set TimeOut=40"
  [focused]="cases/FocusedWave.xml --set dp=0.01 --set TimeOut=20"
  [solitary]="cases/SolitaryWave.xml --set TimeOut=10"
)
pids=()
for r in "${runs[@]}"; do
  left=$((deadline - (SECONDS - start) - 15))
  timeout -s TERM "$left" build-gpu/shoal run ${cmd[$r]} --backend cuda -o "/tmp/wr_$r" --force \
    > "$out/$r.log" 2>&1 &
  pids+=($!)
done
left=$((deadline - (SECONDS - start) - 40))
if [[ $left -gt 60 ]]; then
  OUT=$out FILTER=${FILTER:-'CellList|DamBreak|OtherTerms|Periodic|TwentyMetres|GaugeSums|Restart'} TEST_TIMEOUT=100 \
    timeout "$left" tools/device/sanitize_cuda.sh racecheck
fi
wait "${pids[@]}"
for r in "${runs[@]}"; do
  mkdir -p "$out/$r" && cp -r "/tmp/wr_$r/gauges" "/tmp/wr_$r/run.json" "$out/$r/" 2>/dev/null
  echo "== $r: $(tail -2 "$out/$r.log" | tr '\n' ' ')"
done
echo "wave_runs: done in $((SECONDS - start)) s"
