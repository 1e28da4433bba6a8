#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# scripts/synth.sh OUTDIR TOP...   Yosys synthesis checks (run by `make synth`, see docs/synthesis.md)
#
# For every TOP, two Yosys runs over the sources of rtl/omu.f, default parameters:
#   mem      behavioural SRAM model: hierarchy -check; proc; no latch; opt; memory -nomap;
#            check -assert; stat. Every omu_sram_1rw must hold exactly one inferred $mem.
#   generic  -DOMU_SRAM_BLACKBOX: synth (generic gates), each SRAM one omu_sram_1rw_macro
#            black-box cell; check -assert; stat.
# Both flows then flatten and run check -assert and scc -expect 0 again, so combinational
# loops through module ports are found too.
# Before that: a source check (synth_report.py scan) for two constructs Yosys 0.23 gets wrong
# without an error (packed dimensions on typedef'd types; unpacked arrays of structs), and
# one parse of all files, so a syntax error is reported once.
# Fails (exit 1) on Yosys errors, latches, missing modules, unintended black boxes, check
# problems, combinational loops, and SRAMs not inferred as memories (scripts/synth_report.py).
#
# Output: OUTDIR/<top>_<flow>.{ys,log,json,result.json} (Yosys script, log, netlist, checks),
#         OUTDIR/all_parse.*, OUTDIR/source_check.txt, OUTDIR/summary.txt (also printed).
# Environment: YOSYS (default yosys), PYTHON (python3), SYNTH_TIMEOUT (seconds per Yosys run,
#              300), SYNTH_MEM_MB (virtual memory limit per run, 4096), SYNTH_FLOWS ("mem generic"),
#              SYNTH_JOBS (Yosys runs in parallel, default nproc).
# The limits turn a memory that fell into flip-flops (minutes, GBs) into a quick failure.
set -u -o pipefail

usage() { echo "usage: $0 OUTDIR TOP..." >&2; exit 2; }
[ $# -ge 2 ] || usage

YOSYS=${YOSYS:-yosys}
PYTHON=${PYTHON:-python3}
SYNTH_TIMEOUT=${SYNTH_TIMEOUT:-300}
SYNTH_MEM_MB=${SYNTH_MEM_MB:-4096}
SYNTH_FLOWS=${SYNTH_FLOWS:-"mem generic"}
SYNTH_JOBS=${SYNTH_JOBS:-$(nproc 2>/dev/null || echo 1)}
# A $mem with this many rows or more outside omu_sram_1rw would become that many flip-flops
# in the generic flow (minutes, GBs): refuse it before memory_map. All memories of OMU sit
# behind the wrapper (docs/style.md, practice 8); small register arrays stay below this.
MAX_FLOP_MEM_ROWS=${MAX_FLOP_MEM_ROWS:-256}

mkdir -p "$1" || exit 2
OUTDIR=$(cd "$1" && pwd)
shift
TOPS=("$@")

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
REPORT="$ROOT/scripts/synth_report.py"
FILELIST="rtl/omu.f"
cd "$ROOT" || exit 2

command -v "$YOSYS" >/dev/null || { echo "synth: '$YOSYS' not found (make deps)" >&2; exit 2; }
command -v "$PYTHON" >/dev/null || { echo "synth: '$PYTHON' not found" >&2; exit 2; }

# --- rtl/omu.f: '//' comments, blank lines, +incdir+DIR, +define+X[=Y], one file per line ----
INCS=()
DEFS=()
FILES=()
while IFS= read -r line || [ -n "$line" ]; do
  line=${line%%//*}
  line=$(echo "$line" | sed -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//')
  [ -z "$line" ] && continue
  case "$line" in
    +incdir+*)
      IFS='+' read -r -a parts <<< "${line#+incdir+}"
      for p in "${parts[@]}"; do [ -n "$p" ] && INCS+=("-I$p"); done ;;
    +define+*)
      IFS='+' read -r -a parts <<< "${line#+define+}"
      for p in "${parts[@]}"; do [ -n "$p" ] && DEFS+=("-D$p"); done ;;
    +* | -*)
      echo "synth: $FILELIST: unsupported option '$line'" >&2; exit 2 ;;
    *)
      [ -f "$line" ] || { echo "synth: $FILELIST: file '$line' does not exist" >&2; exit 2; }
      FILES+=("$line") ;;
  esac
done < "$FILELIST"
[ ${#FILES[@]} -gt 0 ] || { echo "synth: $FILELIST lists no files" >&2; exit 2; }

read_cmd() {  # $1: extra read_verilog options
  echo "read_verilog -sv $1 ${DEFS[*]} ${INCS[*]} ${FILES[*]}"
}

# Latch cells: RTL level (after proc) and gate level (after synth).
LATCH_SEL='t:$dlatch t:$adlatch t:$dlatchsr t:$sr t:$_DLATCH_* t:$_DLATCHSR_* t:$_SR_*'

write_script() {  # $1 top, $2 flow, $3 json path
  local top=$1 flow=$2 json=$3
  if [ "$flow" = mem ]; then
    cat <<EOF
# mem flow for $top: behavioural SRAM model, memories inferred and kept as \$mem cells
$(read_cmd "")
hierarchy -check -top $top
proc
log synth-check: latch
select -assert-none $LATCH_SEL
opt
memory -nomap
opt_clean
check -assert
stat
write_json $json
flatten
check -assert
scc -expect 0
EOF
  else
    cat <<EOF
# generic flow for $top: each SRAM is one omu_sram_1rw_macro black box
$(read_cmd "-DOMU_SRAM_BLACKBOX")
hierarchy -check -top $top
synth -top $top -run :fine
log synth-check: big-memory
select -assert-none t:\$mem t:\$mem_v2 %u r:SIZE>=$MAX_FLOP_MEM_ROWS %i
synth -top $top -run fine:
log synth-check: latch
select -assert-none $LATCH_SEL
check -assert
stat
write_json $json
flatten
check -assert
scc -expect 0
EOF
  fi
}

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

# One Yosys run + its analysis, meant to run in the background. Writes $base.status (the
# analysis output) and $base.arc (its exit status). Limits: SYNTH_TIMEOUT, SYNTH_MEM_MB.
run_flow() {  # $1 top, $2 flow ("parse", "mem" or "generic"), $3 base path
  local top=$1 flow=$2 base=$3 t1 rc ypid
  t1=$(now)
  # timeout puts Yosys in its own process group: forward a termination to it.
  ( ulimit -v $((SYNTH_MEM_MB * 1024)) 2>/dev/null
    exec timeout "$SYNTH_TIMEOUT" "$YOSYS" -q -l "$base.log" -s "$base.ys" ) > "$base.stdout" 2>&1 &
  ypid=$!
  trap 'kill -TERM $ypid 2>/dev/null; wait $ypid; exit 130' INT TERM
  wait $ypid
  rc=$?
  trap - INT TERM
  # An error before the log file is opened (e.g. bad command line) is only in stdout.
  [ -s "$base.log" ] || cp "$base.stdout" "$base.log"
  "$PYTHON" "$REPORT" analyze --flow "$flow" --top "$top" --rc "$rc" --log "$base.log" \
    --json "$base.json" --seconds "$(elapsed "$t1")" --timeout "$SYNTH_TIMEOUT" \
    --out "$base.result.json" > "$base.status" 2>&1
  echo $? > "$base.arc"
}

JOB_PIDS=()
on_signal() {
  for p in ${JOB_PIDS[@]+"${JOB_PIDS[@]}"}; do kill -TERM "$p" 2>/dev/null; done
  wait
  echo "synth: interrupted" >&2
  exit 130
}
trap on_signal INT TERM

T0=$(now)
RESULTS=()
NERR=0
FAILED=()

collect() {  # $1 top, $2 flow, $3 base: print the status of a finished run, count failures
  cat "$3.status" 2>/dev/null
  if [ "$(cat "$3.arc" 2>/dev/null)" != 0 ]; then
    NERR=$((NERR + 1))
    FAILED+=("$1/$2")
    echo "  log: $3.log"
  fi
  [ -f "$3.result.json" ] && RESULTS+=("$3.result.json")
  rm -f "$3.status" "$3.arc" "$3.stdout"  # the log has everything
}

# Source check: constructs Yosys 0.23 accepts but synthesizes wrongly without a message.
if ! "$PYTHON" "$REPORT" scan "${FILES[@]}" > "$OUTDIR/source_check.txt"; then
  NERR=$((NERR + 1))
  FAILED+=("source-check")
fi
cat "$OUTDIR/source_check.txt"

# Parse everything once, both ways (model and macro), so a syntax error is reported once.
base="$OUTDIR/all_parse"
rm -f "$base".{log,json,result.json,status,arc,stdout}
{ echo "# parse check: every file of $FILELIST, behavioural model and macro"
  read_cmd ""
  echo "design -reset"
  read_cmd "-DOMU_SRAM_BLACKBOX"
} > "$base.ys"
run_flow all parse "$base" &
JOB_PIDS=($!)
wait "${JOB_PIDS[0]}"
parse_rc=$(cat "$base.arc" 2>/dev/null || echo 1)
collect all parse "$base"
if [ "$parse_rc" != 0 ]; then
  echo "synth: the sources do not parse: no flow run"
  TOPS_RUN=()
else
  TOPS_RUN=("${TOPS[@]}")
fi

# The flows, SYNTH_JOBS at a time; results are printed in TOP/flow order.
JOBS_LIST=()
for top in ${TOPS_RUN[@]+"${TOPS_RUN[@]}"}; do
  for flow in $SYNTH_FLOWS; do
    base="$OUTDIR/${top}_${flow}"
    rm -f "$base".{log,json,result.json,status,arc,stdout}
    write_script "$top" "$flow" "$base.json" > "$base.ys"
    JOBS_LIST+=("$top $flow $base")
  done
done
JOB_PIDS=()
next_print=0
print_ready() {  # print finished runs in order
  local pt pf pb
  while [ "$next_print" -lt ${#JOBS_LIST[@]} ]; do
    read -r pt pf pb <<< "${JOBS_LIST[$next_print]}"
    [ -f "$pb.arc" ] || break
    collect "$pt" "$pf" "$pb"
    next_print=$((next_print + 1))
  done
}
for job in ${JOBS_LIST[@]+"${JOBS_LIST[@]}"}; do
  read -r t f b <<< "$job"
  while [ "$(jobs -rp | wc -l)" -ge "$SYNTH_JOBS" ]; do
    wait -n 2>/dev/null || true
    print_ready
  done
  run_flow "$t" "$f" "$b" &
  JOB_PIDS+=($!)
done
wait
print_ready

echo
if [ ${#RESULTS[@]} -gt 0 ]; then
  "$PYTHON" "$REPORT" summary --source-check "$OUTDIR/source_check.txt" "${RESULTS[@]}" \
    > "$OUTDIR/summary.txt"
  cat "$OUTDIR/summary.txt"
  echo
fi
total=$(awk -v a="$T0" -v b="$(now)" 'BEGIN { printf "%.0f", b - a }')
if [ "$NERR" -eq 0 ]; then
  echo "synth: ${#TOPS[@]} tops, 0 errors (${total} s, $SYNTH_JOBS jobs; logs and summary.txt in $OUTDIR)"
  exit 0
fi
echo "synth: ${#TOPS[@]} tops, $NERR errors: ${FAILED[*]} (${total} s; see $OUTDIR/summary.txt)"
exit 1
