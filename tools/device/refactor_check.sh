#!/bin/bash
# On the GPU machine, after a refactor that must not change a number or a speed: builds this tree (build-gpu)
# and an older commit's tree (build-old, from OLD_TAR, made with `git archive COMMIT -o .carry/old.tar`), then
# runs the CUDA tests, tools/same_numbers.sh on the CUDA backend (old against new, bit for bit), and bench_cuda
# of both, alternating (ABAB), on at most BENCH_MAX particles. Everything goes to $OUT/refactor_check.log.
# usage: OLD_TAR=.carry/old.tar [LEAN=1] tools/device/refactor_check.sh [build|tests|bench]...   (default: all three)
set -u
log=${OUT:-/tmp}/refactor_check.log
exec > >(tee -a "$log") 2>&1
steps=("$@"); [[ ${#steps[@]} -gt 0 ]] || steps=(build tests bench)
cmake=cmake; [[ -x .venv/bin/cmake ]] && cmake=.venv/bin/cmake
xml=(-Dtinyxml2_DIR="$(realpath .carry/tinyxml2)/lib/x86_64-linux-gnu/cmake/tinyxml2")
configure() {  # SRC BUILD
  "$cmake" -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DSHOAL_CUDA=ON -DCMAKE_CUDA_ARCHITECTURES=90 "${xml[@]}" \
    > "$2.configure.log" 2>&1 || { tail -30 "$2.configure.log"; return 1; }
}
for s in "${steps[@]}"; do
  case $s in
    build)
      nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
      rm -rf /tmp/old-src && mkdir -p /tmp/old-src && tar xf "${OLD_TAR:-.carry/old.tar}" -C /tmp/old-src
      mkdir -p build-gpu build-old
      configure . build-gpu && configure /tmp/old-src build-old || exit 1
      t0=$SECONDS
      bench=(bench_cuda); [[ -n ${LEAN:-} ]] && bench=()  # LEAN=1: no benchmark builds (a short device window)
      "$cmake" --build build-gpu -j 10 --target shoal test_cuda_backend "${bench[@]}" > build-gpu.build.log 2>&1 &
      new_pid=$!
      "$cmake" --build build-old -j 6 --target shoal "${bench[@]}" > build-old.build.log 2>&1 &
      old_pid=$!
      wait $new_pid || { grep -m20 -B2 -A8 error build-gpu.build.log; exit 1; }
      echo "refactor_check: new tree built in $((SECONDS - t0)) s"
      wait $old_pid || { grep -m20 -B2 -A8 error build-old.build.log; exit 1; }
      echo "refactor_check: old tree (shoal, bench_cuda) built in $((SECONDS - t0)) s" ;;
    tests)
      ctest --test-dir build-gpu -L cuda --output-on-failure 2>&1 | tail -25
      SAME_NUMBERS_DIR=/tmp/same-cuda tools/same_numbers.sh build-old/shoal build-gpu/shoal --backend cuda ;;
    bench)
      for r in $(seq "${ROUNDS:-2}"); do
        for b in build-old build-gpu; do
          echo "== $b round $r"
          "$b/bench/bench_cuda" "${BENCH_MAX:-1.2e6}" 2>&1 | grep -E "^\| [0-9]"
        done
      done ;;
    *) echo "refactor_check: unknown step $s"; exit 2 ;;
  esac
done
