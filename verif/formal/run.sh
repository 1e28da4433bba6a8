#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# verif/formal/run.sh: the formal proofs of OMU (docs/formal.md), with yosys-smtbmc and z3.
#
#   verif/formal/run.sh [-o OUTDIR] [-k] [FILTER...]
#
# For every proof: Yosys builds the SMT2 model from the proof's script, then yosys-smtbmc
# runs bounded model checking (BMC), temporal induction (where the proof closes it) and
# cover analysis. Every planted bug (mutant) is a copy of the RTL with one sed edit; its
# BMC must FAIL on the named assertion. A FILTER keeps the jobs whose name contains it.
#
#   -o OUTDIR   work and log directory (default: build/formal); one folder per job, with
#               the Yosys log, the solver logs and, on a failure, the trace (trace*.vcd)
#   -k          keep going: run every job even after one misses its expected result
#
# Exit: 0 every job gave its expected result; 1 at least one did not (or a tool failed);
# 77 yosys, yosys-smtbmc or z3 is missing and CI is not "true" (ctest reports a skip;
# under CI=true a missing tool is a failure, exit 1).
# Environment: OMU_FORMAL_TIMEOUT seconds per solver run (default 600).
set -uo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
OUT=$ROOT/build/formal
KEEP_GOING=0
FILTERS=()
while [ $# -gt 0 ]; do
  case $1 in
    -o) OUT=$2; shift 2 ;;
    -k) KEEP_GOING=1; shift ;;
    -h|--help) sed -n '5,21p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "run.sh: unknown option $1" >&2; exit 1 ;;
    *) FILTERS+=("$1"); shift ;;
  esac
done
TIMEOUT=${OMU_FORMAL_TIMEOUT:-600}
SOLVER=z3

for tool in yosys yosys-smtbmc $SOLVER; do
  if ! command -v "$tool" > /dev/null; then
    if [ "${CI:-}" = "true" ]; then
      echo "run.sh: $tool not found (make deps installs it); CI=true: failing" >&2
      exit 1
    fi
    echo "run.sh: SKIPPED: $tool not found (make deps installs it)"
    exit 77
  fi
done

# ---------------------------------------------------------------------------------------------
# The proofs: proof NAME SCRIPT DEFINES BMC_STEPS INDUCTION_STEPS COVER_STEPS
#   DEFINES: space-separated NAME=VALUE for the Yosys preprocessor ("-" for none)
#   INDUCTION_STEPS 0: induction not attempted (docs/formal.md says why)
# ---------------------------------------------------------------------------------------------
P_NAME=(); P_YS=(); P_DEFS=(); P_BMC=(); P_IND=(); P_COV=()
proof() {
  P_NAME+=("$1"); P_YS+=("$2"); P_DEFS+=("$3"); P_BMC+=("$4"); P_IND+=("$5"); P_COV+=("$6")
}
proof fifo_d4 omu_fifo_formal.ys "OMU_FORMAL_FIFO_DEPTH=4" 16 4 10
proof fifo_d3 omu_fifo_formal.ys "OMU_FORMAL_FIFO_DEPTH=3" 12 4 10
proof fifo_d1 omu_fifo_formal.ys "OMU_FORMAL_FIFO_DEPTH=1" 8 4 8
proof stack_d4 omu_prune_stack_formal.tcl "OMU_FORMAL_STACK_DEPTH=4" 12 4 10
proof stack_d3 omu_prune_stack_formal.tcl "OMU_FORMAL_STACK_DEPTH=3" 12 4 10
proof stack_d2 omu_prune_stack_formal.tcl "OMU_FORMAL_STACK_DEPTH=2" 10 4 8
proof stack_d1 omu_prune_stack_formal.tcl "OMU_FORMAL_STACK_DEPTH=1" 8 4 8
proof axil omu_axil_slave_formal.ys - 12 4 12

# ---------------------------------------------------------------------------------------------
# The planted bugs: [MUTANT_STEPS=N] mutant NAME PROOF FILE SED_EXPR EXPECTED_ASSERT
#   FILE is relative to the repository; SED_EXPR must change it (checked); the BMC of PROOF
#   on the mutated copy must fail, with EXPECTED_ASSERT among the failed assertions (BMC
#   runs on after the first failure, --keep-going, so that an inductive-strengthening
#   assertion failing first does not hide the port-level one named here). MUTANT_STEPS sets
#   the BMC depth (default: the proof's).
# ---------------------------------------------------------------------------------------------
M_NAME=(); M_PROOF=(); M_FILE=(); M_SED=(); M_EXPECT=(); M_STEPS=()
mutant() {
  M_NAME+=("$1"); M_PROOF+=("$2"); M_FILE+=("$3"); M_SED+=("$4"); M_EXPECT+=("$5")
  M_STEPS+=("${MUTANT_STEPS:-0}")
}
# full_o one entry early
mutant fifo_full_off_by_one fifo_d4 rtl/prim/omu_fifo.sv \
  's/assign full_o      = (count_q == FullCount);/assign full_o      = (count_q == FullCount - 1'"'"'b1);/' \
  FullFlag_A
# the write pointer does not wrap at Depth-1 (only visible at a non-power-of-two depth)
mutant fifo_wptr_no_wrap fifo_d3 rtl/prim/omu_fifo.sv \
  's/wptr_d = (wptr_q == LastPtr) ? '"'"'0 : wptr_q + 1'"'"'b1;/wptr_d = wptr_q + 1'"'"'b1;/' \
  PtrsInRange_A
# clr_i is ignored
mutant fifo_clr_ignored fifo_d4 rtl/prim/omu_fifo.sv \
  's/    if (clr_i) begin/    if (1'"'"'b0) begin/' \
  ClrEmpties_A
# clr_i resets the pointers but not the count
mutant fifo_clr_keeps_count fifo_d4 rtl/prim/omu_fifo.sv \
  's/      count_d = '"'"'0;//' \
  CountMatchesPtrs_A
# the output reads the write pointer's entry
mutant fifo_out_reads_wptr fifo_d4 rtl/prim/omu_fifo.sv \
  's/out_data_o = out_data_o | ({Width{rptr_q == /out_data_o = out_data_o | ({Width{wptr_q == /' \
  TrackedAtHead_A

# a pop of an empty stack is carried out (the count wraps)
MUTANT_STEPS=8 mutant stack_pop_empty_allowed stack_d4 rtl/pe/omu_prune_stack.sv \
  's/assign underflow = pop_i \&\& empty_o;/assign underflow = 1'"'"'b0;/' \
  Count_A
# a push does not write the old top back to the SRAM
MUTANT_STEPS=8 mutant stack_no_writeback stack_d4 rtl/pe/omu_prune_stack.sv \
  's/if (!empty_o \&\& !top_saved_q) begin/if (!empty_o \&\& top_saved_q) begin/' \
  Top_A
# a pop reads the SRAM one row too high
MUTANT_STEPS=8 mutant stack_pop_reads_top_row stack_d4 rtl/pe/omu_prune_stack.sv \
  's/sram_addr     = AddrW'"'"'(count_q - CountW'"'"'(2));/sram_addr     = AddrW'"'"'(count_q - CountW'"'"'(1));/' \
  Top_A
# the top keeps coming from the SRAM read data after the cycle of the read
MUTANT_STEPS=8 mutant stack_rdata_sticky stack_d4 rtl/pe/omu_prune_stack.sv \
  's/top_in_sram_d = 1'"'"'b0;  /top_in_sram_d = top_in_sram_q;/' \
  Top_A
# clear_i leaves the count alone
MUTANT_STEPS=8 mutant stack_clear_ignored stack_d4 rtl/pe/omu_prune_stack.sv \
  's/      count_d     = '"'"'0;//' \
  Count_A
# BVALID dropped before BREADY
mutant axil_bvalid_dropped axil rtl/reg/omu_axil_slave.sv \
  's/bvalid_d     = bvalid_q \& !s_axil_bready;/bvalid_d     = 1'"'"'b0;/' \
  BHold_A
# a second write accepted while the first waits for its ack
mutant axil_second_write axil rtl/reg/omu_axil_slave.sv \
  's/!wr_ready_q \& !wr_pending_q \&/!wr_ready_q \&/' \
  OneWriteOutstanding_A
# a write accepted while B is still stalled
mutant axil_write_over_stalled_b axil rtl/reg/omu_axil_slave.sv \
  's/(!bvalid_q | s_axil_bready);/1'"'"'b1;/' \
  BHold_A
# R answers on ARVALID alone, without the handshake
mutant axil_r_without_handshake axil rtl/reg/omu_axil_slave.sv \
  's/    if (ar_hs) begin/    if (s_axil_arvalid) begin/' \
  RAfterRead_A
# RRESP ignores reg_rerr_i
mutant axil_rresp_okay axil rtl/reg/omu_axil_slave.sv \
  's/rresp_d  = reg_rerr_i ? RespSlvErr : RespOkay;/rresp_d  = RespOkay;/' \
  RData_A
# RDATA not zeroed on SLVERR
mutant axil_rdata_on_slverr axil rtl/reg/omu_axil_slave.sv \
  "s/rdata_d  = reg_rerr_i ? 32'h0 : reg_rdata_i;/rdata_d  = reg_rdata_i;/" \
  RData_A
# WSTRB not passed on
mutant axil_wstrb_forced axil rtl/reg/omu_axil_slave.sv \
  "s/assign reg_wstrb_o = s_axil_wstrb;/assign reg_wstrb_o = 4'hF;/" \
  WritePayload_A

# ---------------------------------------------------------------------------------------------
selected() {
  local f
  [ ${#FILTERS[@]} -eq 0 ] && return 0
  for f in "${FILTERS[@]}"; do
    case $1 in *"$f"*) return 0 ;; esac
  done
  return 1
}

proof_index() {
  local i
  for i in "${!P_NAME[@]}"; do
    [ "${P_NAME[$i]}" = "$1" ] && { echo "$i"; return 0; }
  done
  return 1
}

mkdir -p "$OUT"
RESULTS=()   # "job|check|result|expected|seconds"
MISSES=0
T_START=$(date +%s)

record() {  # job check result expected seconds
  RESULTS+=("$1|$2|$3|$4|$5")
  local mark=ok
  if [ "$3" != "$4" ]; then
    mark=MISS
    MISSES=$((MISSES + 1))
  fi
  printf '%-28s %-10s %-8s (expected %-6s) %4ss  %s\n' "$1" "$2" "$3" "$4" "$5" "$mark"
}

# prepare_job DIR [FILE SED]: a work folder with rtl/ and verif/formal/ as the scripts read
# them; with FILE and SED, rtl/ is a copy with FILE mutated.
prepare_job() {
  local dir=$1
  rm -rf "$dir"
  mkdir -p "$dir/verif"
  ln -s "$ROOT/verif/formal" "$dir/verif/formal"
  if [ $# -eq 1 ]; then
    ln -s "$ROOT/rtl" "$dir/rtl"
    return 0
  fi
  local file=$2 expr=$3
  cp -r "$ROOT/rtl" "$dir/rtl"
  sed -i -e "$expr" "$dir/$file"
  if cmp -s "$ROOT/$file" "$dir/$file"; then
    echo "run.sh: the sed edit did not change $file: $expr" >&2
    return 1
  fi
  diff -u "$ROOT/$file" "$dir/$file" > "$dir/mutation.diff"
  return 0
}

# build_model DIR SCRIPT DEFINES: Yosys writes DIR/model.smt2. A .ys script gets the
# DEFINES as preprocessor defines (yosys -D), a .tcl script (yosys -c) as environment.
build_model() {
  local dir=$1 script=$2 defs=$3 args=() envs=() d
  if [ "$defs" != "-" ]; then
    for d in $defs; do args+=(-D "$d"); envs+=("$d"); done
  fi
  case $script in
    *.tcl) (cd "$dir" && env "${envs[@]}" yosys -q -l yosys.log -c "verif/formal/$script" \
              > /dev/null 2>&1) ;;
    *) (cd "$dir" && yosys -q -l yosys.log "${args[@]}" "verif/formal/$script" \
          > /dev/null 2>&1) ;;
  esac
}

# smtbmc DIR LOG ARGS...: runs yosys-smtbmc on DIR/model.smt2; prints PASSED, FAILED,
# TIMEOUT or ERROR. --unroll: z3 stalls on the default encoding's uninterpreted functions.
smtbmc() {
  local dir=$1 log=$2
  shift 2
  (cd "$dir" && timeout "$TIMEOUT" yosys-smtbmc -s "$SOLVER" --unroll "$@" model.smt2 \
     > "$log" 2>&1)
  local rc=$?
  if [ $rc -eq 124 ]; then echo TIMEOUT; return; fi
  if grep -q 'Status: PASSED' "$dir/$log"; then echo PASSED
  elif grep -q 'Status: FAILED' "$dir/$log"; then echo FAILED
  else echo ERROR; fi
}

stop_if_missed() {
  if [ "$MISSES" -gt 0 ] && [ "$KEEP_GOING" -eq 0 ]; then
    echo "run.sh: stopping after a missed expectation (-k runs every job); logs in $OUT"
    summary
    exit 1
  fi
}

summary() {
  local total=$(( $(date +%s) - T_START ))
  {
    echo "| job | check | result | expected | seconds |"
    echo "|---|---|---|---|---|"
    local r
    for r in "${RESULTS[@]}"; do
      IFS='|' read -r j c res exp s <<< "$r"
      echo "| $j | $c | $res | $exp | $s |"
    done
  } > "$OUT/results.md"
  echo "run.sh: ${#RESULTS[@]} checks, $MISSES missed, ${total}s; table in $OUT/results.md"
}

timed() {  # runs "$@", sets ELAPSED
  local t0
  t0=$(date +%s)
  RESULT=$("$@")
  ELAPSED=$(( $(date +%s) - t0 ))
}

# ---------------------------------------------------------------------------------------------
# Proofs
# ---------------------------------------------------------------------------------------------
for i in "${!P_NAME[@]}"; do
  name=${P_NAME[$i]}
  selected "$name" || continue
  dir=$OUT/$name
  prepare_job "$dir"
  t0=$(date +%s)
  if ! build_model "$dir" "${P_YS[$i]}" "${P_DEFS[$i]}"; then
    record "$name" model ERROR PASSED $(( $(date +%s) - t0 ))
    echo "  Yosys failed: $dir/yosys.log"
    stop_if_missed
    continue
  fi
  timed smtbmc "$dir" bmc.log -t "${P_BMC[$i]}" --dump-vcd trace.vcd
  record "$name" "bmc-${P_BMC[$i]}" "$RESULT" PASSED "$ELAPSED"
  [ "$RESULT" = PASSED ] || grep -E 'Assert failed|failed!' "$dir/bmc.log" | sed 's/^/  /'
  stop_if_missed
  if [ "${P_IND[$i]}" -gt 0 ]; then
    timed smtbmc "$dir" induction.log -i -t "${P_IND[$i]}" --dump-vcd induction.vcd
    record "$name" "ind-${P_IND[$i]}" "$RESULT" PASSED "$ELAPSED"
    [ "$RESULT" = PASSED ] || grep -E 'Assert failed|failed' "$dir/induction.log" | sed 's/^/  /'
    stop_if_missed
  fi
  timed smtbmc "$dir" cover.log -c -t "${P_COV[$i]}"
  record "$name" "cover-${P_COV[$i]}" "$RESULT" PASSED "$ELAPSED"
  [ "$RESULT" = PASSED ] || grep -E 'Unreached' "$dir/cover.log" | sed 's/^/  /'
  stop_if_missed
done

# ---------------------------------------------------------------------------------------------
# Planted bugs: each must make the BMC of its proof fail, on the expected assertion
# ---------------------------------------------------------------------------------------------
for i in "${!M_NAME[@]}"; do
  name=${M_NAME[$i]}
  selected "$name" || continue
  if ! p=$(proof_index "${M_PROOF[$i]}"); then
    echo "run.sh: mutant $name names an unknown proof ${M_PROOF[$i]}" >&2
    exit 1
  fi
  dir=$OUT/mutant_$name
  t0=$(date +%s)
  if ! prepare_job "$dir" "${M_FILE[$i]}" "${M_SED[$i]}" ||
     ! build_model "$dir" "${P_YS[$p]}" "${P_DEFS[$p]}"; then
    record "$name" model ERROR FAILED $(( $(date +%s) - t0 ))
    echo "  preparing the mutant failed: $dir"
    stop_if_missed
    continue
  fi
  steps=${M_STEPS[$i]}
  [ "$steps" -gt 0 ] || steps=${P_BMC[$p]}
  timed smtbmc "$dir" bmc.log -t "$steps" --keep-going --dump-vcd trace%.vcd
  if [ "$RESULT" = FAILED ] &&
     ! grep -q -E "Assert failed in .*: ${M_EXPECT[$i]}( \[failed before\])?\$" "$dir/bmc.log"; then
    RESULT=FAILED-ELSEWHERE
    grep 'Assert failed' "$dir/bmc.log" | sed 's/^/  /'
    echo "  expected ${M_EXPECT[$i]} among the failed assertions"
  fi
  record "$name" "bmc-$steps" "$RESULT" FAILED "$ELAPSED"
  if [ "$RESULT" = FAILED ]; then
    echo "  fails: $(grep 'Assert failed' "$dir/bmc.log" |
      sed 's/^.*Assert failed in [^:]*: //; s/ \[failed before\]$//' | sort -u | tr '\n' ' ')"
  fi
  stop_if_missed
done

summary
[ "$MISSES" -eq 0 ] || exit 1
exit 0
