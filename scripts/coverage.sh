#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# make coverage: the testbenches built with Verilator coverage (line, toggle and the cover
# points of verif/cov/), the ctest suite run on them, and the report (docs/coverage.md).
#
#   scripts/coverage.sh [BUILD_DIR]        default build-cov (never the normal build/)
#
# Steps:
#   1. lint the cover-point modules of verif/cov/ with every top (-Wall, as make lint)
#   2. configure and build BUILD_DIR with -DOMU_COVERAGE=ON
#   3. run ctest there with OMU_COVERAGE_DIR=BUILD_DIR/coverage/dat: every Dut of every test
#      process writes one .dat file (harness/include/omu/sim/dut.h). Not run: the labels
#      `checks` and `formal` (no verilated model of this build) and COV_CTEST_EXCLUDE (a ctest
#      -E regex; default DEFAULT_EXCLUDE below)
#   4. verilator_coverage --write merged.dat and --write-info coverage.info; the line points
#      alone (line.info) through lcov --summary / --list: the per-file line table; the toggle
#      points and the cover points through scripts/coverage_report.py; an annotated copy of
#      the sources (verilator_coverage --annotate, uncovered lines marked with %)
# Everything goes to BUILD_DIR/coverage/ (report/ holds the tables). Environment: JOBS (build
# and ctest parallelism, default nproc), COV_CTEST_EXCLUDE, COV_CTEST_ARGS (more ctest options),
# COV_MIN_LINE (default 95: the script exits 1 when an RTL file with line points is below it
# or a cover point is not covered; the report is written either way), COV_REPORT_ONLY=1 (skip
# lint, build and ctest: only merge and report the .dat files already in coverage/dat).
set -uo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-build-cov}
case "$BUILD" in /*) ;; *) BUILD="$ROOT/$BUILD" ;; esac
JOBS=${JOBS:-$(nproc)}
MIN_LINE=${COV_MIN_LINE:-95}
# Only the testbenches are built (target omu_coverage_tbs, CMakeLists.txt): the tests of the
# other executables are not run. Those without a verilated model (test_ray_vs_octomap,
# test_ray_exact, test_map_export, test_mmio, test_octomap_ref, test_readers, test_scangen,
# the register-generator check) add no RTL coverage; test_omu_sim and test_replay run omu-sim
# and test_top, a second verilated omu_top (the longest compile of this build) and a repeat of
# test_top's TopReplay.Fingerprint. Their ctest entries are <target>_NOT_BUILT in a fresh
# build directory, or the suites below in one where they were built.
DEFAULT_EXCLUDE='(^|/)(RayVsOctomap|RayKeys|RayMaxRange|RayModel|RaySoftFloat|RayExact|RayExactRes|MapExport|Mmio|CompareLeaves|LoaderErrors|Loaders|RayUpdates|Reference|PcdPly|Readers|ReadersBadInput|ScanGen|OmuSim|ReplayTest)\.|^regmap_generated_files_up_to_date$|_NOT_BUILT$'
EXCLUDE=${COV_CTEST_EXCLUDE:-$DEFAULT_EXCLUDE}
COV="$BUILD/coverage"
REPORT="$COV/report"

for tool in verilator verilator_coverage lcov cmake ctest python3; do
  command -v "$tool" >/dev/null || { echo "coverage: $tool not found (make deps)" >&2; exit 2; }
done

start=$(date +%s)
status=0

if [ "${COV_REPORT_ONLY:-0}" = 1 ]; then
  # Only the report, from the .dat files already in BUILD_DIR/coverage/dat (e.g. of tests run
  # by hand with OMU_COVERAGE_DIR set, or of an earlier run).
  built=$start
  tested=$start
else
echo "== coverage: lint of verif/cov/ (every top of make lint)"
for top in omu_sram_1rw omu_fifo omu_ray_caster omu_regs omu_prune_stack omu_pe omu_core omu_top; do
  (cd "$ROOT" && verilator --lint-only -Wall --assert lint/omu.vlt -Iverif/cov -f rtl/omu.f \
     verif/cov/*.sv --top-module "$top") || { echo "coverage: lint of verif/cov failed ($top)" >&2; exit 1; }
done

echo "== coverage: build $BUILD (-DOMU_COVERAGE=ON)"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMU_COVERAGE=ON >/dev/null || exit 1
"$ROOT/scripts/cmake_build.sh" "$BUILD" -j "$JOBS" --target omu_coverage_tbs || exit 1
built=$(date +%s)

echo "== coverage: ctest (excluded: labels checks, formal; -E '$EXCLUDE')"
rm -rf "$COV"
mkdir -p "$COV/dat"
(cd "$BUILD" && OMU_COVERAGE_DIR="$COV/dat" ctest -j "$JOBS" -LE 'checks|formal' -E "$EXCLUDE" \
   --output-on-failure ${COV_CTEST_ARGS:-}) 2>&1 | tee "$COV/ctest.log"
if [ "${PIPESTATUS[0]}" -ne 0 ]; then
  echo "coverage: some tests failed (the report below still counts their coverage)" >&2
  status=1
fi
tested=$(date +%s)
fi

echo "== coverage: merge"
rm -rf "$REPORT" "$COV/merged.dat" "$COV/coverage.info"
mkdir -p "$REPORT"
ndat=$(find "$COV/dat" -name '*.dat' | wc -l)
find "$COV/dat" -name '*.dat' -print0 | xargs -0 verilator_coverage --write "$COV/merged.dat" || exit 1
verilator_coverage --write-info "$COV/coverage.info" "$COV/merged.dat" || exit 1
python3 "$ROOT/scripts/coverage_report.py" "$COV/merged.dat" --root "$ROOT" --out "$REPORT" \
  | tee "$REPORT/summary.txt"
verilator_coverage --write-info "$REPORT/line.info" "$REPORT/line.dat" || exit 1
rm -rf "$COV/annotate"
verilator_coverage --annotate "$COV/annotate" --annotate-min 1 "$COV/merged.dat" >/dev/null || exit 1

echo "== coverage: lines per RTL file (lcov, line and branch points only)"
lcov --quiet --extract "$REPORT/line.info" "$ROOT/rtl/*" -o "$REPORT/line_rtl.info" >/dev/null || exit 1
lcov --list "$REPORT/line_rtl.info" | sed "s|$ROOT/||" | tee "$REPORT/lcov_list.txt"
lcov --summary "$REPORT/line_rtl.info" 2>&1 | tee -a "$REPORT/summary.txt"

# The gate: every RTL file with line points at or above MIN_LINE %, every cover point hit.
python3 - "$REPORT/line_rtl.info" "$MIN_LINE" "$ROOT" <<'EOF' | tee -a "$REPORT/summary.txt"
import sys
info, min_line, root = sys.argv[1], float(sys.argv[2]), sys.argv[3]
files, cur = {}, None
for line in open(info):
    if line.startswith("SF:"):
        cur = line[3:].strip().replace(root + "/", "")
        files[cur] = [0, 0]
    elif line.startswith("DA:") and cur:
        n = int(line.split(",")[1])
        files[cur][1] += 1
        files[cur][0] += n > 0
low = {f: 100.0 * c / t for f, (c, t) in files.items() if t and 100.0 * c / t < min_line}
for f in sorted(low):
    print(f"below {min_line:g} % lines: {f} {low[f]:.1f} %")
print(f"gate: {len(files) - len(low)} of {len(files)} RTL files at or above {min_line:g} % lines")
sys.exit(1 if low else 0)
EOF
[ "${PIPESTATUS[0]}" -eq 0 ] || status=1
grep -q ', 0 not covered$' "$REPORT/cover_points.md" || status=1

end=$(date +%s)
echo "== coverage: $ndat coverage files merged; build $((built - start)) s, tests $((tested - built)) s," \
     "report $((end - tested)) s, total $((end - start)) s"
echo "   $COV/merged.dat, $COV/coverage.info, $COV/annotate/, $REPORT/ (summary.txt, lcov_list.txt," \
     "points.md, cover_points.md, uncovered.md)"
exit $status
