#!/bin/bash
# On the GPU machine: the wave cases of issue 37 at their validation resolutions, side by side on the card.
# Gauges, run.json and logs come back packed in $OUT/wave_runs.tgz (the device tool brings back only a few files
# a call); particle frames stay behind (TimeOut is set past TimeMax). Runs cut by DEADLINE are stopped with
# SIGTERM and keep what they wrote. Do not run compute-sanitizer beside it: on 2026-12-22 a racecheck beside
# these runs slowed them to 144 steps/s (1.6e7 particle-steps/s), a tenth of the card's speed.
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
  -DSHOAL_MPI=OFF -DSHOAL_BUILD_BENCH=OFF "${xml[@]}" > "$out/configure.log" 2>&1 ||
  { tail -30 "$out/configure.log"; exit 1; }
"$cmake" --build build-gpu -j "$(nproc)" --target shoal > "$out/build.log" 2>&1 ||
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
wait "${pids[@]}"
pack=()
for r in "${runs[@]}"; do
  echo "== $r: $(tail -2 "$out/$r.log" | tr '\n' ' ')"
  mv "$out/$r.log" "/tmp/wr_$r/" && pack+=("wr_$r/gauges" "wr_$r/run.json" "wr_$r/$r.log")
done
tar czf "$out/wave_runs.tgz" -C /tmp "${pack[@]}"
echo "wave_runs: done in $((SECONDS - start)) s"
