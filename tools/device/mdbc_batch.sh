#!/bin/bash
# Issue 33's GPU rows in one call (tools/device/gpu_batch.sh builds build-gpu and runs these side by side):
#   cuda-tests      ctest -L cuda (CudaBackend.OtherTermsMatchCpu has mDBC's two variants)
#   stab-mdbc       the stability matrix's mDBC rows, CI and slow, on the CUDA backend, but the 60 s still water's
#   stab-long-K     those (StillWaterLong*, 6 rows), shard K of 3
#   spheric-W-DP    cases/DamBreak3D.xml (SPHERIC Test 2) with walls W (dbc|mdbc) at dp DP to 6 s (tools/spheric2.py)
#   lobovsky-W-DP   cases/Lobovsky2D.xml with walls W at dp DP (tools/lobovsky.py)
#   piston          cases/PistonWaves.xml, DBC, mDBC and mDBC no-slip at dp 0.03 and 0.015 (PISTON_DP) (tools/convergence.py, resumable)
# A run cut by the deadline writes its checkpoint; called again with the same STATE, each goes on from it.
# usage: DEADLINE=S STATE=DIR STATE_OUT=DIR tools/device/mdbc_batch.sh [JOB...]   (default: all of the above)
set -u
batch=${BATCH:-runs/gpu_mdbc}
export BATCH=$batch
shoal_job() {  # NAME CASE WALLS DP TMAX: a run that goes on from its checkpoint if there is one
  local name=$1 case=$2 walls=$3 dp=$4 tmax=$5 d="$batch/$1"
  local sets="--set Boundary=$walls --set dp=$dp --set TimeMax=$tmax"
  echo "$name:if [[ -f $d/checkpoint.bin ]]; then build-gpu/shoal run $case -o $d --backend cuda --restart $sets; \
else build-gpu/shoal run $case -o $d --backend cuda --force $sets --set TimeOut=$6; fi"
}
jobs=()
for j in "${@:-cuda-tests stab-mdbc stab-long-0 stab-long-1 stab-long-2 spheric-dbc-0.02 spheric-mdbc-0.02 spheric-dbc-0.015 spheric-mdbc-0.015 \
lobovsky-dbc-0.0025 lobovsky-mdbc-0.0025 lobovsky-dbc-0.00125 lobovsky-mdbc-0.00125 piston}"; do
  for k in $j; do
    case $k in
      cuda-tests) jobs+=(cuda-tests) ;;
      stab-mdbc)  jobs+=("stab-mdbc:SHOAL_TEST_BACKEND=cuda build-gpu/tests/test_stability --gtest_filter='*mdbc*'; \
SHOAL_TEST_BACKEND=cuda build-gpu/tests/test_stability_slow --gtest_filter='*mdbc*-*StaysStable/StillWaterLong*'") ;;
      stab-long-*) k=${k#stab-long-}; jobs+=("stab-long-$k:SHOAL_TEST_BACKEND=cuda GTEST_TOTAL_SHARDS=3 GTEST_SHARD_INDEX=$k \
build-gpu/tests/test_stability_slow --gtest_filter='*StaysStable/StillWaterLong*mdbc*'") ;;
      spheric-*)  w=${k#spheric-}; jobs+=("$(shoal_job "$k" cases/DamBreak3D.xml "${w%%-*}" "${w#*-}" 6 1)") ;;
      lobovsky-*) w=${k#lobovsky-}; jobs+=("$(shoal_job "$k" cases/Lobovsky2D.xml "${w%%-*}" "${w#*-}" 0.72 0.1)") ;;
      piston)     jobs+=("piston:python3 tools/convergence.py cases/PistonWaves.xml --backend cuda \
--shoal build-gpu/shoal --dp ${PISTON_DP:-0.03 0.015} --formulations case mdbc mdbc-noslip --jobs 6 --progress-every 120 -o $batch/mdbc_piston") ;;
      *) echo "mdbc_batch: unknown job '$k'" >&2; exit 2 ;;
    esac
  done
done
[[ ${DRY:-0} == 1 ]] && { printf "%s\n" "${jobs[@]}"; exit 0; }
exec "$(dirname "$0")/gpu_batch.sh" "${jobs[@]}"
