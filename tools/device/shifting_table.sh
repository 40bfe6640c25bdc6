#!/bin/bash
# On the GPU machine: the runs of issue 39's table, all configurations at once, each on one CPU core
# (BACKEND=cpu, the default) or on the GPU (BACKEND=cuda, SHOAL=build-gpu/shoal built beforehand, ONE_AT_A_TIME=1).
#   build    build-cpu (no CUDA: quick), the shoal target only
#   still    StillWater2D to STILL_TIME s (10) for every configuration (a frame a second); DEADLINE s at most (520),
#            then the runs stop with a checkpoint and the next `still` goes on from them
#   piston   PistonWaves (dp 0.03) to 16 s for every configuration
#   table    tools/shifting_table.py over the batch, to $OUT/shifting_table.md
# Runs go to runs/issue39/ (git-ignored, so kept between calls while the machine stays warm).  usage: tools/device/shifting_table.sh STEP...
set -u
log=${OUT:-/tmp}/shifting_table.log
exec > >(tee -a "$log") 2>&1
cmake=cmake; [[ -x .venv/bin/cmake ]] && cmake=.venv/bin/cmake
xml=(-Dtinyxml2_DIR="$(realpath .carry/tinyxml2)/lib/x86_64-linux-gnu/cmake/tinyxml2")
configs=("none|Shifting=none" "advanced|Shifting=advanced")
for m in nobound nofixed full; do
  for f in skillen lind; do
    for t in 0 1.5; do configs+=("$m-$f-tfs$t|Shifting=$m ShiftForm=$f ShiftTFS=$t"); done
  done
done
batch() {  # KIND CASE TIMEMAX TIMEOUT
  local kind=$1 case=$2 tmax=$3 tout=$4 pids=()
  for c in "${configs[@]}"; do
    local name=${c%%|*} sets=() dir="runs/issue39/${kind}_${c%%|*}"
    for kv in ${c#*|}; do sets+=(--set "$kv"); done
    local mode=(--force); [[ -f $dir/checkpoint.bin ]] && mode=(--restart)
    timeout -s TERM "${DEADLINE:-520}" "${SHOAL:-build-cpu/shoal}" run --backend "${BACKEND:-cpu}" "$case" -o "$dir" "${sets[@]}" --set TimeMax="$tmax" \
      --set TimeOut="$tout" --threads 1 -q "${mode[@]}" > "$dir.stderr" 2>&1 &
    pids+=($!)
    [[ ${ONE_AT_A_TIME:-0} == 1 ]] && wait $!  # processes sharing one GPU slice it: ~2.4x slower in all
  done
  wait "${pids[@]}"
  for c in "${configs[@]}"; do
    echo "$kind ${c%%|*}: $(grep -m1 '^finished\|^failed\|^interrupted' "runs/issue39/${kind}_${c%%|*}/log.txt" 2>/dev/null)"
  done
}
mkdir -p runs/issue39
for s in "$@"; do
  case $s in
    build)
      t0=$SECONDS
      "$cmake" -S . -B build-cpu -DCMAKE_BUILD_TYPE=Release -DSHOAL_CUDA=OFF -DSHOAL_MPI=OFF -DSHOAL_BUILD_TESTS=OFF \
        -DSHOAL_BUILD_BENCH=OFF "${xml[@]}" > build-cpu.configure.log 2>&1 || { tail -20 build-cpu.configure.log; exit 1; }
      "$cmake" --build build-cpu -j "$(nproc)" --target shoal > build-cpu.build.log 2>&1 ||
        { grep -m20 -A5 error build-cpu.build.log; exit 1; }
      echo "shifting_table: built in $((SECONDS - t0)) s" ;;
    still) batch still cases/StillWater2D.xml "${STILL_TIME:-10}" 1 ;;
    piston) batch piston cases/PistonWaves.xml 16 0.5 ;;
    table)
      python3 tools/shifting_table.py runs/issue39 | tee "${OUT:-/tmp}/shifting_table.md"
      for d in runs/issue39/*/; do  # the diagnostics of each run come home beside the table
        n=$(basename "$d"); [[ -f $d/diagnostics.csv ]] && cp "$d/diagnostics.csv" "${OUT:-/tmp}/diagnostics_$n.csv"
      done ;;
    *) echo "shifting_table: unknown step $s"; exit 2 ;;
  esac
done
