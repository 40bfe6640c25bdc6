#!/usr/bin/env bash
# A run on a shared machine (issue 38): 200 steps of PistonWaves with 2 OpenMP threads while BUSY other
# processes (default 2) keep the cores busy, with OpenMP's spinning wait (libgomp's default, what Shoal ran
# with before it chose the passive policy itself) and with Shoal's own choice. Alternates the two (ABAB),
# prints the wall times and their ratio. A benchmark, never a test: the figures depend on the machine.
#   bench/shared_machine.sh [BUILD] [ROUNDS]
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
busy=${BUSY:-2}
shoal=$build/shoal
[[ -x $shoal ]] || { echo "bench: no $shoal (make build-shoal first)" >&2; exit 2; }
out=$(mktemp -d)
pids=()
cleanup() { kill "${pids[@]}" 2>/dev/null || true; rm -rf "$out"; }
trap cleanup EXIT
for ((i = 0; i < busy; ++i)); do (while :; do :; done) & pids+=($!); done
run() {  # prints the wall seconds of one run; $1 = extra environment
  local t0 t1
  t0=$(date +%s.%N)
  env $1 "$shoal" run cases/PistonWaves.xml -o "$out/run" --force --quiet --threads 2 --max-steps 200 >/dev/null
  t1=$(date +%s.%N)
  python3 -c "print(f'{$t1 - $t0:.2f}')"
}
spin=(); passive=()
for ((r = 0; r < rounds; ++r)); do
  spin+=("$(run GOMP_SPINCOUNT=300000)")  # libgomp's default spin count, so Shoal keeps the user's setting
  passive+=("$(run SHOAL_BENCH=1)")        # nothing set: Shoal chooses OMP_WAIT_POLICY=passive
done
echo "PistonWaves, 200 steps, 2 threads, beside $busy busy processes, on $(nproc) cores:"
echo "  spinning wait (libgomp default): ${spin[*]} s"
echo "  shoal's choice (passive wait)  : ${passive[*]} s"
python3 -c "a=min(map(float,'${spin[*]}'.split())); b=min(map(float,'${passive[*]}'.split())); print(f'  ratio spinning/passive (best of each): {a/b:.2f}')"
