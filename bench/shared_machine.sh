#!/usr/bin/env bash
# OpenMP's wait policy on an idle and on a shared machine (issue 38): 200 steps of PistonWaves with 2 threads,
# first on the idle machine, then beside BUSY processes (default 2) that keep the cores busy, each with
# libgomp's spinning wait (GOMP_SPINCOUNT=300000, its default), the passive wait (OMP_WAIT_POLICY=passive) and
# with nothing set (Shoal's own choice: app/main.cpp looks at the running threads at the start). Alternates
# them, ROUNDS times (default 3), and prints the best wall time of each. A benchmark, never a test.
#   bench/shared_machine.sh [BUILD] [ROUNDS]
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
busy=${BUSY:-2}
shoal=$build/shoal
[[ -x $shoal ]] || { echo "bench: no $shoal (make build-shoal first)" >&2; exit 2; }
out=$(mktemp -d)
pids=()
cleanup() { [[ ${#pids[@]} -eq 0 ]] || kill "${pids[@]}" 2> /dev/null || true; rm -rf "$out"; }
trap cleanup EXIT
run() {  # the wall seconds of one run; $1 = its environment
  local t0 t1
  rm -rf "$out/run"
  t0=$(date +%s.%N)
  env $1 "$shoal" run cases/PistonWaves.xml -o "$out/run" --quiet --threads 2 --max-steps 200 > /dev/null
  t1=$(date +%s.%N)
  python3 -c "print(f'{$t1 - $t0:.2f}')"
}
best() { python3 -c "import sys; print(min(map(float, sys.argv[1:])))" "$@"; }
report() {
  local spin=() passive=() chosen=()
  for ((r = 0; r < rounds; ++r)); do
    spin+=("$(run GOMP_SPINCOUNT=300000)")
    passive+=("$(run OMP_WAIT_POLICY=passive)")
    chosen+=("$(run SHOAL_BENCH=1)")
  done
  printf '  %-24s spinning %6.2f s   passive %6.2f s   shoal'"'"'s choice %6.2f s (%s)\n' "$1" "$(best "${spin[@]}")" \
    "$(best "${passive[@]}")" "$(best "${chosen[@]}")" \
    "$("$shoal" check cases/PistonWaves.xml --threads 2 | sed -n 's/.*threads, \([^)]*\)).*/\1/p')"
}
echo "PistonWaves, 200 steps, 2 threads, $(nproc) cores, best of $rounds:"
report "idle machine"
for ((i = 0; i < busy; ++i)); do (while :; do :; done) & pids+=($!); done
sleep 1
report "beside $busy busy processes"
