#!/bin/bash
# The GPU rows of docs/ in one call to a GPU machine: configures and builds build-gpu with CUDA, then runs the
# named jobs (the CUDA tests among them if `cuda-tests` is named) side by side on the card until a deadline.
# Runs cut by the deadline are stopped with SIGTERM, so that each writes its checkpoint: bring the batch folder
# back and call again with the same jobs to go on (tools/convergence.py resumes from run.json and checkpoints).
# usage: DEADLINE=S BATCH=DIR tools/device/gpu_batch.sh JOB...
#   DEADLINE  seconds from the start for everything (default 540); BATCH  where runs and logs go (default runs/gpu)
#   TINYXML2  a TinyXML2 copy made by tools/device/pack_tinyxml2.sh (default .carry/tinyxml2), used if it exists
#   JOB       one of the names below, or NAME:COMMAND for anything else (run with bash -c, log in BATCH/NAME.log)
#   STATE     a folder that carries the batch between calls (the machine may go back in between): at the start,
#             if BATCH does not exist, it is unpacked from STATE/state.tgz.*
#   STATE_OUT where the end packs BATCH (logs, run.json, gauges, checkpoints; not the particle snapshots) as
#             state.tgz.* in 15 MiB pieces, the size the device tool brings back ($OUT there). Copy them home into
#             an emptied STATE (e.g. .carry/state: a stale piece would join the archive) and carry it next call.
#   MPS       1: run the jobs under an NVIDIA MPS server of this batch's own (started here, stopped at the end),
#             so that the kernels of small runs share the SMs instead of taking turns on the card (a 2D run of
#             50,000 particles fills a fraction of an H100's SMs). No card setting changes: MPS is a user-space
#             server. If it cannot start, or a probe run fails under it, the jobs run without it (the log says).
set -u
start=$SECONDS
deadline=${DEADLINE:-540}
batch=${BATCH:-runs/gpu}
if [[ -n ${STATE:-} && ! -d $batch ]] && compgen -G "$STATE/state.tgz.*" > /dev/null; then
  mkdir -p "$(dirname "$batch")" && cat "$STATE"/state.tgz.* | tar xzf - -C "$(dirname "$batch")" \
    && echo "gpu_batch: went on from the batch packed in $STATE"
fi
mkdir -p "$batch"
left() { echo $((deadline - (SECONDS - start))); }
py=python3; [[ -x .venv/bin/python3 ]] && py=.venv/bin/python3
cmake=cmake; [[ -x .venv/bin/cmake ]] && cmake=.venv/bin/cmake  # here Debian's cmake cannot drive nvcc 13 (README)
tinyxml2=${TINYXML2:-.carry/tinyxml2}
conv="$py tools/convergence.py cases/PistonWaves.xml --backend cuda --shoal build-gpu/shoal --progress-every 120"
job_command() {
  case $1 in
    cuda-tests)      echo "ctest --test-dir build-gpu -L cuda --output-on-failure" ;;
    ncp-test)        echo "SHOAL_TEST_BACKEND=cuda build-gpu/tests/test_regression_piston_ncp" ;;
    stability)       echo "SHOAL_TEST_BACKEND=cuda build-gpu/tests/test_stability" ;;
    stability-steep) echo "SHOAL_TEST_BACKEND=cuda build-gpu/tests/test_stability --gtest_filter='*Steep*'" ;;
    stability-slow)  echo "SHOAL_TEST_BACKEND=cuda build-gpu/tests/test_stability_slow" ;;
    # The 60 s still-water rows of the slow matrix (the standard row is in docs/stability.md) in N processes
    # (gtest shards): stillwater-K-N runs shard K of N.
    stillwater-*-*)  k=${1#stillwater-}; echo "SHOAL_TEST_BACKEND=cuda GTEST_TOTAL_SHARDS=${k#*-} GTEST_SHARD_INDEX=${k%-*} \
build-gpu/tests/test_stability_slow --gtest_filter='*StillWater*-*StillWaterLong_standard'" ;;
    # The seed's study 1 (issue 9): standard vs advanced vs advanced + ALE, h/dp 2.0, 16 s; the dps after the dash,
    # comma-separated (study1-0.03,0.015), in one batch so that the report fits an order over them.
    study1-*)        d=${1#study1-}; echo "$conv --dp ${d//,/ } --hdp 2.0 --formulations std adv adv-ale --jobs 9 \
--set TimeMax=16 --set TimeOut=8 -o $batch/study1" ;;
    # The seed's study 2 (issues 5 and 9): ALE alone and with the NC pressure at h/dp 2.0, 1.5, 1.3, dp 0.015.
    study2)          echo "$conv --dp 0.015 --hdp 2.0 1.5 1.3 --formulations adv-ale2 adv-ale2-ncp --jobs 6 --set TimeMax=14 --set TimeOut=1 -o $batch/study2" ;;
    *:*)             echo "${1#*:}" ;;
    *)               return 1 ;;
  esac
}
for j in "$@"; do
  job_command "$j" > /dev/null || { echo "gpu_batch: unknown job '$j'" >&2; exit 2; }
done

nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$batch/gpu.txt"
xml=()
[[ -d $tinyxml2 ]] && xml=(-Dtinyxml2_DIR="$(realpath "$tinyxml2")/lib/x86_64-linux-gnu/cmake/tinyxml2")
"$cmake" -S . -B build-gpu -DCMAKE_BUILD_TYPE=Release -DSHOAL_CUDA=ON -DCMAKE_CUDA_ARCHITECTURES="${ARCH:-90}" "${xml[@]}" \
  > "$batch/configure.log" 2>&1 || { tail -40 "$batch/configure.log"; exit 1; }
"$cmake" --build build-gpu -j "$(nproc)" > "$batch/build.log" 2>&1 || { grep -m20 -B2 -A6 "error" "$batch/build.log"; exit 1; }
echo "gpu_batch: built in $((SECONDS - start)) s, $(left) s left"

mps_stop() { :; }
if [[ ${MPS:-0} == 1 ]]; then
  export CUDA_MPS_PIPE_DIRECTORY=/tmp/shoal-mps-$$/pipe CUDA_MPS_LOG_DIRECTORY=/tmp/shoal-mps-$$/log
  mkdir -p "$CUDA_MPS_PIPE_DIRECTORY" "$CUDA_MPS_LOG_DIRECTORY"
  if nvidia-cuda-mps-control -d && build-gpu/shoal run cases/TaylorGreen2D.xml --backend cuda --max-steps 20 \
       --quiet --force -o "$batch/mps_probe" > "$batch/mps_probe.log" 2>&1; then
    echo "gpu_batch: jobs run under MPS (probe passed)"
    mps_stop() { echo quit | nvidia-cuda-mps-control; }
  else
    echo "gpu_batch: MPS did not start or its probe failed (see $batch/mps_probe.log); jobs run without it"
    echo quit | nvidia-cuda-mps-control 2> /dev/null
    unset CUDA_MPS_PIPE_DIRECTORY CUDA_MPS_LOG_DIRECTORY
  fi
fi

pids=()
for j in "$@"; do
  name=${j%%:*}
  cmd=$(job_command "$j")
  limit=$(( $(left) - 40 )); (( limit > 0 )) || limit=1
  (timeout --signal=TERM --kill-after=30 "$limit" bash -c "$cmd" > "$batch/$name.log" 2>&1
   echo "gpu_batch: $name exited $? at $((SECONDS - start)) s" | tee -a "$batch/$name.log") &
  pids+=($!)
done
wait "${pids[@]}"
mps_stop
for j in "$@"; do echo "=== ${j%%:*}"; tail -15 "$batch/${j%%:*}.log"; done
if [[ -n ${STATE_OUT:-} ]]; then
  mkdir -p "$STATE_OUT" && rm -f "$STATE_OUT"/state.tgz.*  # pieces of an earlier, longer archive would join it
  tar czf - -C "$(dirname "$batch")" --exclude=particles "$(basename "$batch")" | split -b 15M - "$STATE_OUT/state.tgz."
  echo "gpu_batch: packed $batch into $STATE_OUT ($(du -ch "$STATE_OUT"/state.tgz.* | tail -1 | cut -f1))"
fi
