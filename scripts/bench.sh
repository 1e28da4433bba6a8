#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# make bench: the benchmarks of docs/performance.md, from scratch.
#   scripts/bench.sh [BUILD_DIR]          (default: build)
# 1. builds omu-scangen, omu-octomap-bench and omu-sim and omu-sim-fast with BENCH_ROWS rows per
#    bank, -j1;
# 2. generates the three workloads (omu-scangen presets) into BUILD/bench/ unless an identical
#    one is already there (BENCH_REGEN=1 forces), and the simulated subsets;
# 3. times OctoMap on every full workload and every subset (omu-octomap-bench, medians of
#    BENCH_RUNS runs, default 3);
# 4. simulates every subset with omu-sim-fast (BENCH_SIM_BUILD=checked: omu-sim; ray semantics,
#    0.2 m, the sensor's max range, checked against OctoMap); the FR-079 "subset" is the whole
#    workload;
# 5. simulator speed side by side: omu-sim (checked build) and omu-sim-fast on the same inputs,
#    the main job and the first scans of each subset (--check none);
# 6. writes docs/performance.md and docs/perf/*.png (scripts/bench_report.py, gnuplot).
# Not part of make test. About 45 minutes on the project's 2-core machine (2026-12-25, the
# path-cached PE: the workloads ~4 minutes the first time, then kept; OctoMap's timing runs
# ~14; the simulations ~23, of which the whole FR-079 workload ~7 and the first 20,000 New
# College scans ~13; the speed comparison ~5), and the omu-sim builds if they are not there.
#
# Environment: OMU_DATA_DIR (default ../shared/data), BENCH_RUNS, BENCH_REGEN, and the simulated
# subsets BENCH_SUB_FR079, BENCH_SUB_CAMPUS, BENCH_SUB_NEWCOLLEGE as "A:B EVERY" (scans A..B-1,
# every EVERY-th point), BENCH_DOC (default docs/performance.md), BENCH_PLOTS (default docs/perf),
# BENCH_SIM_BUILD (fast | checked: the build that simulates the subsets), BENCH_SPEED=0 skips
# step 5, BENCH_SPEED_FR079/_CAMPUS/_NEWCOLLEGE (the --scans of each subset step 5 runs).
# Smoke test of the pipeline only (not the benchmark): BENCH_SCANS_FR079/_CAMPUS/_NEWCOLLEGE=N
# shorten the workloads, BENCH_OUT moves the results (default BUILD/bench).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
BUILD=${1:-build}
BUILD=$(mkdir -p "$BUILD" && cd "$BUILD" && pwd)
DATA=${OMU_DATA_DIR:-$ROOT/../shared/data}
RUNS=${BENCH_RUNS:-3}
OUT=${BENCH_OUT:-$BUILD/bench}
DOC=${BENCH_DOC:-docs/performance.md}
PLOTS=${BENCH_PLOTS:-docs/perf}
RES=0.2

declare -A SUB=(
  [fr079]=${BENCH_SUB_FR079:-"0:66 1"}
  [campus]=${BENCH_SUB_CAMPUS:-"0:4 2"}
  [newcollege]=${BENCH_SUB_NEWCOLLEGE:-"0:20000 1"}
)
# Max range of each preset's sensor (omu-scangen presets); passed to OctoMap and omu-sim.
declare -A RANGE=([fr079]=30 [campus]=50 [newcollege]=30)
WORKLOADS=(fr079 campus newcollege)

t_start=$(date +%s)
# The tree the bench builds from (the report names it; the tree may move on while the bench runs).
commit=$(git describe --always --dirty --abbrev=10 2>/dev/null || echo n/a)
log() { printf 'bench: [%4ds] %s\n' "$(( $(date +%s) - t_start ))" "$*"; }

for m in fr_079 fr_campus new_college; do
  [ -r "$DATA/octomap_dataset_maps/$m.bt" ] || { echo "bench: $DATA/octomap_dataset_maps/$m.bt missing (OMU_DATA_DIR)" >&2; exit 2; }
done
command -v gnuplot >/dev/null || { echo "bench: gnuplot missing (make deps installs it: gnuplot-nox)" >&2; exit 2; }

# ---- 1. tools ----------------------------------------------------------------------------------
[ -f "$BUILD/CMakeCache.txt" ] || cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
log "building omu-scangen omu-octomap-bench"
cmake --build "$BUILD" -j1 --target omu-scangen omu-octomap-bench >/dev/null
# omu-sim and omu-sim-fast with BENCH_ROWS rows per bank (default 524288) in their own build
# directory: the campus subset needs ~10^5 rows in its busiest PE, more than the default
# omu-sim's 16384 (rows do not change the cycle count, only what fits). BENCH_SIM=path uses
# another omu-sim instead (its omu-sim-fast next to it).
ROWS=${BENCH_ROWS:-524288}
if [ -n "${BENCH_SIM:-}" ]; then
  SIM=$BENCH_SIM
else
  SIM=$BUILD/bench-sim/omu-sim
  if ! grep -qx "OMU_SIM_ROWS:STRING=$ROWS" "$BUILD/bench-sim/CMakeCache.txt" 2>/dev/null; then
    log "configuring $BUILD/bench-sim (OMU_SIM_ROWS=$ROWS)"
    cmake -S . -B "$BUILD/bench-sim" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMU_SIM_ROWS="$ROWS" >/dev/null
  fi
  log "building omu-sim and omu-sim-fast with $ROWS rows per bank in $BUILD/bench-sim (minutes if their sources changed)"
  scripts/cmake_build.sh "$BUILD/bench-sim" -j1 --target omu-sim omu-sim-fast >/dev/null
fi
SIM_FAST=$(dirname "$SIM")/omu-sim-fast
case ${BENCH_SIM_BUILD:-fast} in
  fast) SIM_RUN=$SIM_FAST ;;
  checked) SIM_RUN=$SIM ;;
  *) echo "bench: BENCH_SIM_BUILD=${BENCH_SIM_BUILD}: expected fast or checked" >&2; exit 2 ;;
esac
[ -x "$SIM_RUN" ] || { echo "bench: $SIM_RUN missing" >&2; exit 2; }
mkdir -p "$OUT"

# ---- 2. workloads ------------------------------------------------------------------------------
src_hash=$(cat harness/src/scangen/scangen.cpp harness/include/omu/scangen/scangen.h harness/tools/omu_scangen.cpp | md5sum | cut -d' ' -f1)
for w in "${WORKLOADS[@]}"; do
  args=(--preset "$w" --data-dir "$DATA")
  nscans_var="BENCH_SCANS_${w^^}"
  [ -z "${!nscans_var:-}" ] || args+=(--scans "${!nscans_var}")
  stamp="$src_hash ${args[*]}"
  if [ "${BENCH_REGEN:-0}" = 1 ] || [ ! -f "$OUT/$w.graph" ] || [ "$(cat "$OUT/$w.stamp" 2>/dev/null)" != "$stamp" ]; then
    log "generating $w (omu-scangen ${args[*]})"
    rm -f "$OUT/$w.stamp"
    "$BUILD/omu-scangen" "${args[@]}" -o "$OUT/$w.graph" --poses "$OUT/$w.poses.txt" --json "$OUT/$w.scangen.json" 2>"$OUT/$w.scangen.log"
    echo "$stamp" >"$OUT/$w.stamp"
  else
    log "$w: workload up to date ($OUT/$w.graph)"
  fi
  read -r range every <<<"${SUB[$w]}"
  "$BUILD/omu-scangen" --subset "$OUT/$w.graph" --scans "$range" --every "$every" -o "$OUT/${w}_sim.graph" 2>>"$OUT/$w.scangen.log"
  printf '{"scans": "%s", "every": %s}\n' "$range" "$every" >"$OUT/${w}_sim.subset.json"
done

# ---- 3. OctoMap on this machine ----------------------------------------------------------------
for w in "${WORKLOADS[@]}"; do
  log "OctoMap on $w (full workload, ray form and insertPointCloud, $RUNS runs each)"
  "$BUILD/omu-octomap-bench" "$OUT/$w.graph" --res $RES --max-range "${RANGE[$w]}" --runs "$RUNS" \
    --json "$OUT/$w.octomap.json" 2>"$OUT/$w.octomap.log"
  log "OctoMap on the simulated subset of $w"
  "$BUILD/omu-octomap-bench" "$OUT/${w}_sim.graph" --res $RES --max-range "${RANGE[$w]}" --runs "$RUNS" \
    --json "$OUT/${w}_sim.octomap.json" 2>"$OUT/${w}_sim.octomap.log"
done

# ---- 4. the accelerator, simulated -------------------------------------------------------------
for w in "${WORKLOADS[@]}"; do
  log "omu-sim on the subset of $w (scans ${SUB[$w]% *}, every ${SUB[$w]#* }-th point)"
  rc=0
  "$SIM_RUN" "$OUT/${w}_sim.graph" --res $RES --max-range "${RANGE[$w]}" --mode ray --check final \
    --json "$OUT/${w}_sim.omu.json" -q >"$OUT/${w}_sim.omu.txt" 2>"$OUT/${w}_sim.omu.log" || rc=$?
  log "$(basename "$SIM_RUN") $w: exit $rc, $(grep -E '^  (cycles|result) ' "$OUT/${w}_sim.omu.txt" | tr -s ' ' | tr '\n' ';')"
done

# ---- 5. simulator speed: the checked and the fast build on the same inputs --------------------
# Back to back on each input, so both see about the same load from other jobs; the load average
# before each run goes into speed.json. Only the simulation of the scans is compared
# (sim_wall_s; --check none).
declare -A SPEED=(
  [fr079]=${BENCH_SPEED_FR079:-"0:2"}
  [campus]=${BENCH_SPEED_CAMPUS:-"0:1"}
  [newcollege]=${BENCH_SPEED_NEWCOLLEGE:-"0:200"}
)
if [ "${BENCH_SPEED:-1}" != 0 ]; then
  speed_json="$OUT/speed.json"
  echo "[" >"$speed_json.tmp"
  sep=""
  speed_run() {  # name build-label exe args...
    local name=$1 label=$2 exe=$3 rc=0
    shift 3
    local load
    load=$(cut -d' ' -f1 /proc/loadavg)
    "$exe" "$@" --check none -q --json "$OUT/speed_${name}_${label}.json" >/dev/null 2>"$OUT/speed_${name}_${label}.log" || rc=$?
    [ $rc = 0 ] || { echo "bench: $exe on $name failed (exit $rc, $OUT/speed_${name}_${label}.log)" >&2; exit 1; }
    printf '%s{"input": "%s", "build": "%s", "load_before": %s, "report": "%s"}\n' "$sep" "$name" "$label" "$load" \
      "speed_${name}_${label}.json" >>"$speed_json.tmp"
    sep=","
  }
  log "simulator speed: main job (embedded scan.dat), checked build then fast build"
  speed_run main checked "$SIM"
  speed_run main fast "$SIM_FAST"
  for w in "${WORKLOADS[@]}"; do
    log "simulator speed: $w subset, scans ${SPEED[$w]}, checked build then fast build"
    speed_run "$w" checked "$SIM" "$OUT/${w}_sim.graph" --scans "${SPEED[$w]}" --res $RES --max-range "${RANGE[$w]}"
    speed_run "$w" fast "$SIM_FAST" "$OUT/${w}_sim.graph" --scans "${SPEED[$w]}" --res $RES --max-range "${RANGE[$w]}"
  done
  echo "]" >>"$speed_json.tmp"
  mv "$speed_json.tmp" "$speed_json"
else
  rm -f "$OUT/speed.json"
fi

# ---- 6. the report -----------------------------------------------------------------------------
wall=$(( $(date +%s) - t_start ))
log "writing $DOC and $PLOTS/*.png"
python3 scripts/bench_report.py --bench "$OUT" --doc "$DOC" --plots "$PLOTS" --wall "$wall" --runs "$RUNS" --commit "$commit" \
  --paper ../shared/spec/omu-paper.tex
log "done in $(( $(date +%s) - t_start )) s"
