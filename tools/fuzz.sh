#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang with ASan + UBSan) in build-fuzz and runs each for
# FUZZ_SECONDS (default 30) on a corpus made here: the shipped cases for fuzz_case (with a dictionary of the
# format's names and every parameter key), a real checkpoint.bin and its truncations for fuzz_checkpoint.
# A finding (crash, sanitizer report, leak, timeout, a non-CaseError) fails the script and leaves its input
# in build-fuzz/findings/: make it a unit test.
#   tools/fuzz.sh [SHOAL_BINARY]   (the built solver, for the parameter keys and the checkpoint; default build/shoal)
set -euo pipefail
cd "$(dirname "$0")/.."
shoal=${1:-build/shoal}
seconds=${FUZZ_SECONDS:-30}
out=build-fuzz
cmake=.venv/bin/cmake
command -v clang++ > /dev/null || { echo "fuzz: clang++ is missing (make setup installs it)" >&2; exit 2; }
[[ -f $out/CMakeCache.txt ]] || CC=clang CXX=clang++ "$cmake" -S tests/fuzz -B $out -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
"$cmake" --build $out -j "$(nproc)" > $out/build.log 2>&1 || { tail -30 $out/build.log; exit 1; }
mkdir -p $out/corpus/case $out/corpus/checkpoint $out/findings
cp cases/*.xml tests/fuzz/*.xml $out/corpus/case/
{ cat tests/fuzz/case.dict; "$shoal" params --markdown | awk -F'`' '/^\| `/ {printf "\"%s\"\n", $2}'; } > $out/case.dict
run=$(mktemp -d)
"$shoal" run cases/PatchTest2D.xml -o "$run/r" --quiet --max-steps 3 > /dev/null 2>&1 || true
if [[ -f $run/r/checkpoint.bin ]]; then
  cp "$run/r/checkpoint.bin" $out/corpus/checkpoint/full.bin
  size=$(stat -c %s "$run/r/checkpoint.bin")
  for n in 0 8 64 $((size / 2)) $((size - 1)); do head -c "$n" "$run/r/checkpoint.bin" > $out/corpus/checkpoint/cut_$n.bin; done
fi
rm -rf "$run"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for target in case checkpoint; do
  dict=(); [[ $target == case ]] && dict=(-dict=$out/case.dict)
  log=$out/fuzz_$target.log
  if "$out/fuzz_$target" $out/corpus/$target "${dict[@]}" -max_total_time="$seconds" -max_len=16384 -timeout=10 \
       -rss_limit_mb=2048 -artifact_prefix=$out/findings/${target}_ -print_final_stats=1 > "$log" 2>&1; then
    echo "fuzz_$target: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{print $2}') executions in ${seconds} s, no finding"
  else
    status=1
    echo "fuzz_$target: FINDING (see $log and $out/findings/)"
    grep -m5 -E "ERROR|SUMMARY|fuzz_$target:" "$log" || tail -20 "$log"
  fi
done
exit $status
