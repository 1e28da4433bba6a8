#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# make soak: the long soak of verif/soak/ (docs/verification.md, "Soak"): voxel updates through
# omu_pe, omu_core and omu_top against the bit-exact models and OctoMap. Not part of make test
# (ctest runs a slice of each, label soak-slice).
#   scripts/soak.sh [BUILD_DIR]          (default: build)
# Environment:
#   SOAK_LEVELS         levels to run, in order (default "pe core top")
#   SOAK_PE_UPDATES     updates through omu_pe   (default 1e8)
#   SOAK_CORE_UPDATES   updates through omu_core (default 1e8)
#   SOAK_TOP_UPDATES    updates through omu_top  (default 1e8)
#   SOAK_PE_SECONDS, SOAK_CORE_SECONDS, SOAK_TOP_SECONDS
#                       a wall-time budget per level (default none): the level ends with the
#                       episode in which it runs out, and its result line says so
#   OMU_SEED            one seed for every level (default: a fresh seed per level, printed)
#   SOAK_PARALLEL=1     run the levels at the same time instead of one after the other
#   SOAK_NICE           nice level of the runs (default 10)
#   SOAK_OUT            logs and report (default BUILD/soak); the report is SOAK_OUT/report.txt
#   SOAK_NO_BUILD=1     do not build the three testbenches first
# Each level writes SOAK_OUT/<level>.log (progress every 30 s, the result line at the end) and
# appends its block to the report: command, seed, start/end (UTC), wall time, the testbench's
# result line (updates, episodes, seed, rate, prunes, expands, refused updates, ...), exit code.
# A failure prints the replay line of the failing episode in the log. Exit status 1 if any
# level failed.
set -uo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
BUILD=${1:-build}
BUILD=$(mkdir -p "$BUILD" && cd "$BUILD" && pwd)
LEVELS=${SOAK_LEVELS:-pe core top}
OUT=${SOAK_OUT:-$BUILD/soak}
NICE=${SOAK_NICE:-10}
REPORT=$OUT/report.txt
mkdir -p "$OUT"

declare -A SECONDS_BUDGET=(
  [pe]=${SOAK_PE_SECONDS:-0}
  [core]=${SOAK_CORE_SECONDS:-0}
  [top]=${SOAK_TOP_SECONDS:-0}
)
declare -A UPDATES=(
  [pe]=${SOAK_PE_UPDATES:-1e8}
  [core]=${SOAK_CORE_UPDATES:-1e8}
  [top]=${SOAK_TOP_UPDATES:-1e8}
)

if [ -z "${SOAK_NO_BUILD:-}" ]; then
  [ -f "$BUILD/CMakeCache.txt" ] || cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo || exit 1
  targets=""
  for l in $LEVELS; do targets="$targets test_soak_$l"; done
  "$ROOT/scripts/cmake_build.sh" "$BUILD" -j "${JOBS:-2}" --target $targets || exit 1
fi

run_level() {
  local level=$1 n=${UPDATES[$1]} budget=${SECONDS_BUDGET[$1]} seed exe log start end t0 t1 rc result
  exe=$BUILD/verif/soak/test_soak_$level
  log=$OUT/$level.log
  seed=${OMU_SEED:-$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')}
  start=$(date -u +%FT%TZ)
  t0=$(date +%s)
  echo "soak: omu_$level, $n updates, time budget ${budget}s, seed $seed, log $log"
  OMU_SEED=$seed OMU_SOAK_UPDATES=$n OMU_SOAK_SECONDS=$budget nice -n "$NICE" "$exe" >"$log" 2>&1
  rc=$?
  t1=$(date +%s)
  end=$(date -u +%FT%TZ)
  result=$(grep -E '^\[soak\] omu_[a-z]+ result:' "$log" | tail -1)
  [ -n "$result" ] || result="(no result line: see $log)"
  {
    echo "level    omu_$level"
    echo "command  OMU_SEED=$seed OMU_SOAK_UPDATES=$n OMU_SOAK_SECONDS=$budget nice -n $NICE $exe"
    echo "seed     $seed"
    echo "start    $start"
    echo "end      $end"
    echo "wall_s   $((t1 - t0))"
    echo "result   $result"
    echo "exit     $rc"
    echo
  } >>"$REPORT"
  echo "soak: omu_$level exit $rc: $result"
  return $rc
}

echo "soak run $(date -u +%FT%TZ) on $(hostname), $(nproc) cores, commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null)" >>"$REPORT"
fail=0
if [ -n "${SOAK_PARALLEL:-}" ]; then
  pids=()
  for l in $LEVELS; do
    run_level "$l" &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p" || fail=1; done
else
  for l in $LEVELS; do run_level "$l" || fail=1; done
fi
if [ $fail -eq 0 ]; then echo "soak: PASS (report $REPORT)"; else echo "soak: FAIL (report $REPORT)"; fi
exit $fail
