#!/bin/bash
# On the GPU machine: the MPI build (CUDA + Open MPI) and its checks. Steps:
#   build    build-gpu with CUDA and MPI: shoal, the CUDA tests and the MPI tests
#   tests    ctest -L cuda; the MPI tests on the CPU backend; the MPI runs again with every side on the GPU
#            (SHOAL_MPI_TEST_BACKEND=cuda: np ranks share the one card)
#   scaling  strong scaling on the machine's CPU cores: RANKS ranks x (cores / ranks) threads on a 2D dam break of
#            ~0.13 M particles (dp 0.004), STEPS steps, output off; and 1, 2, 4 ranks on the one GPU on the 3D dam break
# Everything goes to $OUT/mpi_check.log.  usage: tools/device/mpi_check.sh [build|tests|scaling]...
set -u
log=${OUT:-/tmp}/mpi_check.log
exec > >(tee -a "$log") 2>&1
steps=("$@"); [[ ${#steps[@]} -gt 0 ]] || steps=(build tests scaling)
cmake=cmake; [[ -x .venv/bin/cmake ]] && cmake=.venv/bin/cmake
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
xml=(-Dtinyxml2_DIR="$(realpath .carry/tinyxml2)/lib/x86_64-linux-gnu/cmake/tinyxml2")
cores=$(nproc)
run_split() {  # LABEL NP THREADS ARGS...: the run's wall time and each rank's split (the log's last lines)
  local label=$1 np=$2 threads=$3; shift 3
  local dir=/tmp/mpi_check_$label
  rm -rf "$dir"
  if [[ $np == 0 ]]; then build-gpu/shoal run "$@" -o "$dir" --threads "$threads" -q
  else mpirun --oversubscribe --bind-to none -np "$np" build-gpu/shoal run "$@" -o "$dir" --threads "$threads" -q; fi
  echo "== $label (np $np, $threads threads): $(grep -m1 '^finished\|^failed\|^interrupted' "$dir/log.txt")"
  grep '^rank ' "$dir/log.txt" | sed 's/^/   /'
}
for s in "${steps[@]}"; do
  case $s in
    build)
      nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
      mpirun --version | head -1
      t0=$SECONDS
      "$cmake" -S . -B build-gpu -DCMAKE_BUILD_TYPE=Release -DSHOAL_CUDA=ON -DCMAKE_CUDA_ARCHITECTURES=90 \
        -DSHOAL_BUILD_BENCH=OFF "${xml[@]}" > build-gpu.configure.log 2>&1 || { tail -30 build-gpu.configure.log; exit 1; }
      grep "Shoal:" build-gpu.configure.log
      "$cmake" --build build-gpu -j "$cores" --target shoal test_cuda_backend test_mpi_runs test_mpi_decomposition \
        > build-gpu.build.log 2>&1 || { grep -m20 -B2 -A8 error build-gpu.build.log; exit 1; }
      echo "mpi_check: built in $((SECONDS - t0)) s" ;;
    tests)
      ctest --test-dir build-gpu -L cuda --output-on-failure 2>&1 | tail -6
      ctest --test-dir build-gpu -L mpi --output-on-failure 2>&1 | grep -E "apart|tests passed|Failed|FAILED|Failure" | head -30
      echo "== the MPI runs on the GPU"
      SHOAL_MPI_TEST_BACKEND=cuda build-gpu/tests/test_mpi_runs 2>&1 | grep -E "apart|OK \]|FAILED|Failure|evaluates" | head -40 ;;
    scaling)
      dam="cases/DamBreak2D.xml --set dp=${SCALING_DP:-0.004} --set TimeOut=10 --max-steps ${STEPS:-300}"
      run_split cpu_threads 0 "$cores" $dam
      for np in ${RANKS:-1 2 4 8 16}; do run_split "cpu_np$np" "$np" $((cores / np)) $dam; done
      dam3="cases/DamBreak3D.xml --set dp=${GPU_DP:-0.01} --set TimeOut=10 --max-steps ${GPU_STEPS:-200} --backend cuda"
      run_split gpu_alone 0 1 $dam3
      for np in 1 2 4; do run_split "gpu_np$np" "$np" 1 $dam3; done ;;
    *) echo "mpi_check: unknown step $s"; exit 2 ;;
  esac
done
