#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# scripts/synth.sh OUTDIR SPEC...   Yosys synthesis checks (run by `make synth`, see docs/synthesis.md)
#
# SPEC is TOP (runs the flows of SYNTH_FLOWS) or TOP:FLOW[,FLOW...]. Flows, each one Yosys run
# over the sources of rtl/omu.f:
#   mem      behavioural SRAM model: proc; no latch; opt; memory -nomap; check -assert; stat.
#            Every omu_sram_1rw must hold exactly one inferred $mem. Default parameters.
#   generic  -DOMU_SRAM_BLACKBOX: synth (generic gates), each SRAM one omu_sram_1rw_macro
#            black-box cell; check -assert; stat; per-module table. Default parameters.
#   xilinx   behavioural SRAM model, parameters SYNTH_XILINX_PARAMS (reduced memory):
#            synth_xilinx -family xc7; every SRAM must become block RAM (RAMB36E1/RAMB18E1,
#            the 7-series minimum for its shape, no LUT RAM, no flip-flops), no other block
#            RAM, no latch primitives, only Xilinx primitives as black boxes, and the design
#            must fit SYNTH_XILINX_PART; per-module table (LUTs, FFs, BRAMs, DSPs).
#   depth    -DOMU_SRAM_BLACKBOX: synth -flatten -noabc; abc -g AND (delay-oriented script);
#            longest paths in 2-input AND levels between flops, SRAM macros and ports
#            (scripts/synth_depth.py). An ESTIMATE for timing, see docs/synthesis.md.
# mem, generic and xilinx also flatten and run check -assert and scc -expect 0, so
# combinational loops through module ports are found too.
# Every flow is one Yosys run: read, (chparam,) hierarchy, then the flow's passes.
# Before the flows: a source check (synth_report.py scan) for two constructs Yosys 0.23 gets
# wrong without an error (packed dimensions on typedef'd types; unpacked arrays of structs),
# and one parse of all files (and of the examples in rtl/sram/examples/), so a syntax error
# is reported once.
# Fails (exit 1) on Yosys errors, latches, missing modules, unintended black boxes, check
# problems, combinational loops, SRAMs not inferred as memories or not mapped to block RAM,
# and a design that does not fit the FPGA part (scripts/synth_report.py).
#
# Output: OUTDIR/<top>_<flow>.{ys,log,json,result.json} (Yosys scripts, log, netlist, checks),
#         OUTDIR/<top>_<flow>.report.txt (generic, xilinx: per-module table; depth: paths),
#         OUTDIR/all_parse.*, OUTDIR/source_check.txt, OUTDIR/summary.txt (also printed).
# Environment: YOSYS (default yosys), PYTHON (python3), SYNTH_FLOWS (flows of a bare TOP,
#              "mem generic"), SYNTH_TIMEOUT (seconds per Yosys run, 1800), SYNTH_MEM_MB
#              (virtual memory limit per run, 8192: the generic flow of omu_top with the PEs'
#              path caches needs more than 4096 when it flattens), SYNTH_JOBS (Yosys runs in parallel,
#              default nproc), SYNTH_XILINX_PARAMS ("Rows=2048": chparam of the top in the
#              xilinx flow, NAME=VALUE,...), SYNTH_XILINX_PART (xc7k410t; "" = no fit check),
#              MAX_FLOP_MEM_ROWS (256).
# The limits turn a memory that fell into flip-flops (minutes, GBs) into a quick failure.
set -u -o pipefail

usage() { echo "usage: $0 OUTDIR TOP[:FLOW[,FLOW...]]..." >&2; exit 2; }
[ $# -ge 2 ] || usage

YOSYS=${YOSYS:-yosys}
PYTHON=${PYTHON:-python3}
SYNTH_TIMEOUT=${SYNTH_TIMEOUT:-1800}
SYNTH_MEM_MB=${SYNTH_MEM_MB:-8192}
SYNTH_FLOWS=${SYNTH_FLOWS:-"mem generic"}
SYNTH_JOBS=${SYNTH_JOBS:-$(nproc 2>/dev/null || echo 1)}
SYNTH_XILINX_PARAMS=${SYNTH_XILINX_PARAMS-"Rows=2048"}
SYNTH_XILINX_PART=${SYNTH_XILINX_PART-xc7k410t}
# A $mem with this many rows or more outside omu_sram_1rw would become that many flip-flops
# in the generic flow (minutes, GBs): refuse it before memory_map. All memories of OMU sit
# behind the wrapper (docs/style.md, practice 8); small register arrays stay below this.
MAX_FLOP_MEM_ROWS=${MAX_FLOP_MEM_ROWS:-256}
FLOWS_KNOWN="mem generic xilinx depth"

mkdir -p "$1" || exit 2
OUTDIR=$(cd "$1" && pwd)
shift

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
REPORT="$ROOT/scripts/synth_report.py"
FILELIST="rtl/omu.f"
cd "$ROOT" || exit 2

command -v "$YOSYS" >/dev/null || { echo "synth: '$YOSYS' not found (make deps)" >&2; exit 2; }
command -v "$PYTHON" >/dev/null || { echo "synth: '$PYTHON' not found" >&2; exit 2; }

# --- the specs: TOP or TOP:FLOW,FLOW -------------------------------------------------------
SPECS=()  # "top flow" pairs, in order
TOPS=()
for spec in "$@"; do
  top=${spec%%:*}
  if [ "$top" = "$spec" ]; then flows=$SYNTH_FLOWS; else flows=${spec#*:}; flows=${flows//,/ }; fi
  [[ "$top" =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] || { echo "synth: bad top '$top'" >&2; exit 2; }
  TOPS+=("$top")
  for f in $flows; do
    case " $FLOWS_KNOWN " in *" $f "*) ;; *) echo "synth: unknown flow '$f' ($spec)" >&2; exit 2 ;; esac
    SPECS+=("$top $f")
  done
done
XPARAMS=()  # chparam arguments of the xilinx flow
if [ -n "$SYNTH_XILINX_PARAMS" ]; then
  IFS=',' read -r -a kvs <<< "$SYNTH_XILINX_PARAMS"
  for kv in "${kvs[@]}"; do
    [[ "$kv" =~ ^[A-Za-z_][A-Za-z0-9_]*=[0-9]+$ ]] || { echo "synth: SYNTH_XILINX_PARAMS: bad '$kv' (NAME=NUMBER)" >&2; exit 2; }
    XPARAMS+=("-set ${kv%%=*} ${kv#*=}")
  done
fi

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

# Latch cells: RTL level (after proc), gate level (after synth), Xilinx primitives.
LATCH_SEL='t:$dlatch t:$adlatch t:$dlatchsr t:$sr t:$_DLATCH_* t:$_DLATCHSR_* t:$_SR_*'
XLATCH_SEL='t:LD t:LDC t:LDP t:LDCE t:LDPE t:LDCPE t:LDCE_1 t:LDPE_1'
BIGMEM_SEL="t:\$mem t:\$mem_v2 %u r:SIZE>=$MAX_FLOP_MEM_ROWS %i"
XILINX_SYNTH="synth_xilinx -family xc7 -noiopad -noclkbuf"
# ABC script of the depth flow: structural hashing, then delay-oriented AIG synthesis with
# choices (&synch2) and SOP balancing (&if -g), then mapping onto AND + NOT (unit delays).
# ABC's default script (&dch; &nf) optimizes area and can triple the depth of an adder.
DEPTH_ABC="$OUTDIR/depth.abc"
echo "strash; &get -n; &st; &synch2; &if -g; &put; map" > "$DEPTH_ABC"

write_script() {  # $1 top, $2 flow, $3 base
  local top=$1 flow=$2 base=$3 opt=""
  [ "$flow" = generic ] || [ "$flow" = depth ] && opt="-DOMU_SRAM_BLACKBOX"
  echo "# $flow flow for $top"
  read_cmd "$opt"
  if [ "$flow" = xilinx ] && [ ${#XPARAMS[@]} -gt 0 ]; then
    echo "chparam ${XPARAMS[*]} $top"
    echo "hierarchy -check -top $top"
    echo "rename -top $top"
  else
    echo "hierarchy -check -top $top"
  fi
  case "$flow" in
    mem) cat <<EOF
# behavioural SRAM model, memories inferred and kept as \$mem cells
proc
log synth-check: latch
select -assert-none $LATCH_SEL
opt
memory -nomap
opt_clean
check -assert
stat
write_json $base.json
flatten
check -assert
scc -expect 0
EOF
    ;;
    generic) cat <<EOF
# each SRAM is one omu_sram_1rw_macro black box
synth -top $top -run :fine
log synth-check: big-memory
select -assert-none $BIGMEM_SEL
synth -top $top -run fine:
log synth-check: latch
select -assert-none $LATCH_SEL
check -assert
stat
write_json $base.json
flatten
check -assert
scc -expect 0
EOF
    ;;
    xilinx) cat <<EOF
# Xilinx 7-series, behavioural SRAM model (block RAM inference), parameters: ${SYNTH_XILINX_PARAMS:-default}
proc
log synth-check: latch
select -assert-none $LATCH_SEL
design -save rtl
flatten
check -assert
scc -expect 0
design -load rtl
$XILINX_SYNTH -top $top -run :map_ffram
log synth-check: big-memory
select -assert-none $BIGMEM_SEL
$XILINX_SYNTH -top $top -run map_ffram:
log synth-check: latch
select -assert-none $LATCH_SEL $XLATCH_SEL
check -assert
stat -tech xilinx
write_json $base.json
EOF
    ;;
    depth) cat <<EOF
# logic depth: flat AIG (2-input ANDs), SRAMs are macro black boxes
synth -flatten -top $top -noabc -run :fine
log synth-check: big-memory
select -assert-none $BIGMEM_SEL
synth -flatten -top $top -noabc -run fine:
abc -g AND -script $DEPTH_ABC
opt_clean
log synth-check: latch
select -assert-none $LATCH_SEL
check -assert
scc -expect 0
stat
write_json $base.json
EOF
    ;;
  esac
}

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

yosys_run() {  # $1 script, $2 log: one Yosys run under the limits; returns its status
  # timeout puts Yosys in its own process group: forward a termination to it.
  local ypid rc
  ( ulimit -v $((SYNTH_MEM_MB * 1024)) 2>/dev/null
    exec timeout "$SYNTH_TIMEOUT" "$YOSYS" -q -l "$2" -s "$1" ) >> "$base_stdout" 2>&1 &
  ypid=$!
  trap 'kill -TERM $ypid 2>/dev/null; wait $ypid; exit 130' INT TERM
  wait $ypid
  rc=$?
  trap - INT TERM
  return $rc
}

# One flow (one Yosys run) + its analysis, meant to run in the background.
# Writes $base.status (the analysis output) and $base.arc (its exit status). Limits:
# SYNTH_TIMEOUT and SYNTH_MEM_MB per Yosys run.
run_flow() {  # $1 top, $2 flow ("parse", "mem", "generic", "xilinx", "depth"), $3 base path
  local top=$1 flow=$2 base=$3 t1 rc=0 extra=()
  base_stdout="$base.stdout"
  : > "$base_stdout"
  t1=$(now)
  yosys_run "$base.ys" "$base.log"; rc=$?
  # An error before the log file is opened (e.g. bad command line) is only in stdout.
  [ -s "$base.log" ] || cp "$base_stdout" "$base.log"
  case "$flow" in
    generic | xilinx | depth) extra+=(--report "$base.report.txt") ;;
  esac
  if [ "$flow" = xilinx ]; then
    extra+=(--part "$SYNTH_XILINX_PART" --params "$SYNTH_XILINX_PARAMS")
  fi
  "$PYTHON" "$REPORT" analyze --flow "$flow" --top "$top" --rc "$rc" --log "$base.log" \
    --json "$base.json" --seconds "$(elapsed "$t1")" --timeout "$SYNTH_TIMEOUT" \
    --out "$base.result.json" "${extra[@]}" > "$base.status" 2>&1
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

# Parse everything once, both ways (model and macro), so a syntax error is reported once;
# then the SRAM examples of rtl/sram/examples/ (not in the file list): each file parsed on
# its own, and the ASIC example elaborated over its macro model in two shapes.
base="$OUTDIR/all_parse"
rm -f "$base".{log,json,result.json,status,arc,stdout}
EX=rtl/sram/examples
{ echo "# parse check: every file of $FILELIST, behavioural model and macro"
  read_cmd ""
  echo "design -reset"
  read_cmd "-DOMU_SRAM_BLACKBOX"
  for f in "$EX"/*.sv; do
    [ -f "$f" ] || continue
    echo "design -reset"
    echo "read_verilog -sv ${INCS[*]} $f"
  done
  if [ -f "$EX/omu_sram_1rw_asic.sv" ] && [ -f "$EX/sram_sp_4096x64.sv" ]; then
    for shape in "-set Depth 4096 -set Width 64" "-set Depth 10240 -set Width 100"; do
      echo "design -reset"
      echo "read_verilog -sv ${INCS[*]} $EX/sram_sp_4096x64.sv $EX/omu_sram_1rw_asic.sv rtl/sram/omu_sram_1rw.sv"
      echo "chparam $shape omu_sram_1rw"
      echo "hierarchy -check -top omu_sram_1rw"
      echo "proc"
      echo "check -assert"
    done
  fi
} > "$base.ys"
run_flow all parse "$base" &
JOB_PIDS=($!)
wait "${JOB_PIDS[0]}"
parse_rc=$(cat "$base.arc" 2>/dev/null || echo 1)
collect all parse "$base"
if [ "$parse_rc" != 0 ]; then
  echo "synth: the sources do not parse: no flow run"
  SPECS_RUN=()
else
  SPECS_RUN=(${SPECS[@]+"${SPECS[@]}"})
fi

# The flows, SYNTH_JOBS at a time, the longest first (as measured by the previous run in
# OUTDIR, else by kind), so the two long omu_top runs do not end up in sequence. Results
# are printed in the order of the command line.
JOBS_LIST=()   # "top flow base", printing order
COSTED=()      # "cost index", start order
i=0
for spec in ${SPECS_RUN[@]+"${SPECS_RUN[@]}"}; do
  read -r top flow <<< "$spec"
  base="$OUTDIR/${top}_${flow}"
  cost=$(sed -n 's/^ *"seconds": \([0-9.]*\).*/\1/p' "$base.result.json" 2>/dev/null | head -1)
  if [ -z "$cost" ]; then
    case "$flow" in xilinx) cost=200 ;; generic) cost=100 ;; depth) cost=20 ;; *) cost=5 ;; esac
    cost=$((cost + i))  # later tops of the list are the bigger ones
  fi
  rm -f "$base".{log,json,result.json,report.txt,status,arc,stdout}
  write_script "$top" "$flow" "$base" > "$base.ys"
  JOBS_LIST+=("$top $flow $base")
  COSTED+=("$cost $i")
  i=$((i + 1))
done
ORDER=()
if [ ${#COSTED[@]} -gt 0 ]; then
  while read -r _ idx; do ORDER+=("$idx"); done < <(printf '%s\n' "${COSTED[@]}" | sort -k1,1 -g -r)
fi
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
for idx in ${ORDER[@]+"${ORDER[@]}"}; do
  read -r t f b <<< "${JOBS_LIST[$idx]}"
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
# CPU of everything this script waited for (Yosys, ABC, Python), from the shell's `times`.
times > "$OUTDIR/times.txt"  # not in a pipeline: a subshell would report its own children
cpu=$(tail -1 "$OUTDIR/times.txt" | awk '{ n = 0; for (i = 1; i <= 2; i++) { split($i, p, "m"); n += p[1] * 60 + p[2] } printf "%.0f", n }')
load=$(cut -d' ' -f1 /proc/loadavg 2>/dev/null || echo "?")
ntops=$(printf '%s\n' "${TOPS[@]}" | sort -u | wc -l)
if [ "$NERR" -eq 0 ]; then
  echo "synth: $ntops tops, ${#SPECS[@]} flows, 0 errors (${total} s wall, ${cpu} s CPU, $SYNTH_JOBS jobs, load $load; logs and summary.txt in $OUTDIR)"
  exit 0
fi
echo "synth: $ntops tops, ${#SPECS[@]} flows, $NERR errors: ${FAILED[*]} (${total} s wall, ${cpu} s CPU; see $OUTDIR/summary.txt)"
exit 1
