#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# scripts/gls_netlist.sh OUTDIR TOP [--plant NET]
#
# The generic-gate netlist of TOP as Verilog, for the gate-level simulation (verif/gls/,
# docs/verification.md "Gate-level simulation"):
#   1. scripts/synth.sh OUTDIR/synth TOP:generic: the generic flow of `make synth`, with all
#      of its checks (source check, parse check, big-memory and latch checks, check -assert,
#      scc); -DOMU_SRAM_BLACKBOX, each SRAM one omu_sram_1rw_macro black-box cell. Its netlist
#      (OUTDIR/synth/TOP_generic.json, written right after synthesis) is the one that flow
#      reports on: for omu_top, the netlist of make synth itself. (make synth runs no generic
#      flow of omu_pe alone; the omu_pe inside its omu_top run is synthesized by the same
#      passes in another context and may differ by a few cells: docs/verification.md.)
#   2. Yosys reads that netlist back, flattens it (as the generic flow does after writing it),
#      renames TOP to TOP_gl, so that it can sit beside the RTL TOP in one simulation, and
#      writes OUTDIR/TOP_gl.v (write_verilog -noattr). The SRAMs stay omu_sram_1rw_macro
#      instances with their Depth and Width parameters (the simulation gives them a model).
#   3. --plant NET (a planted bug, for the negative test): also writes
#      OUTDIR/planted/TOP_gl.v, the same netlist with ONE gate changed: the gate that drives
#      the net NET (a bit of a named wire, e.g. "stk_push_data[3]", written by Yosys as
#      `assign NET = EXPR;`) is replaced by its complement, `assign NET = ~(EXPR);` (an AND
#      becomes a NAND, and so on). Fails if NET is not driven by exactly one such gate.
# Prints the seconds each step took (gls: ... line); the synth.sh log and summary are in
# OUTDIR/synth/. Environment: YOSYS (yosys), and synth.sh's (SYNTH_TIMEOUT, SYNTH_MEM_MB, ...).
# Exit status: 0 ok, 1 synthesis or a check failed, 2 usage.
set -u -o pipefail

usage() { echo "usage: $0 OUTDIR TOP [--plant NET]" >&2; exit 2; }
[ $# -ge 2 ] || usage
OUT=$1
TOP=$2
shift 2
PLANT=""
while [ $# -gt 0 ]; do
  case "$1" in
    --plant) [ $# -ge 2 ] || usage; PLANT=$2; shift 2 ;;
    *) usage ;;
  esac
done
[[ "$TOP" =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] || { echo "gls: bad top '$TOP'" >&2; exit 2; }

YOSYS=${YOSYS:-yosys}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mkdir -p "$OUT" || exit 2
OUT=$(cd "$OUT" && pwd)
NET="$OUT/${TOP}_gl.v"
JSON="$OUT/synth/${TOP}_generic.json"

now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

# 1. The generic flow of make synth.
t0=$(now)
if ! "$ROOT/scripts/synth.sh" "$OUT/synth" "$TOP:generic" > "$OUT/synth.txt" 2>&1; then
  cat "$OUT/synth.txt"
  echo "gls: the generic flow of $TOP failed (see $OUT/synth/)" >&2
  exit 1
fi
t_synth=$(since "$t0")
[ -s "$JSON" ] || { echo "gls: $JSON missing" >&2; exit 1; }

# 2. Flat netlist, renamed, as Verilog. Written to a temporary name first, so a failed run
#    leaves no netlist that a build would take for up to date.
t1=$(now)
rm -f "$NET" "$NET.tmp"
cat > "$OUT/${TOP}_gl.ys" <<EOF
# gate-level simulation netlist of $TOP (scripts/gls_netlist.sh)
read_json $JSON
hierarchy -top $TOP
flatten
check -assert
# every cell is a Yosys generic gate or flop, or an SRAM macro
select -assert-none t:* t:\$_* %d t:omu_sram_1rw_macro %d
stat
rename $TOP ${TOP}_gl
write_verilog -noattr $NET.tmp
EOF
if ! "$YOSYS" -q -l "$OUT/${TOP}_gl.log" -s "$OUT/${TOP}_gl.ys" > /dev/null 2>&1; then
  tail -20 "$OUT/${TOP}_gl.log"
  echo "gls: writing the netlist failed (see $OUT/${TOP}_gl.log)" >&2
  exit 1
fi
t_write=$(since "$t1")

# 3. The planted bug: one gate replaced by its complement.
if [ -n "$PLANT" ]; then
  mkdir -p "$OUT/planted" || exit 1
  PL="$OUT/planted/${TOP}_gl.v"
  rm -f "$PL"
  if ! python3 - "$NET.tmp" "$PL" "$PLANT" <<'EOF'
import re, sys
src, dst, net = sys.argv[1], sys.argv[2], sys.argv[3]
text = open(src).read()
pat = re.compile(r"^(  assign " + re.escape(net) + r" = )(.+);$", re.M)
hits = pat.findall(text)
if len(hits) != 1:
    sys.exit(f"gls: --plant {net}: {len(hits)} gates drive it in {src} (need exactly 1)")
expr = hits[0][1]
if re.fullmatch(r"[\\A-Za-z0-9_$.\[\]: ]+", expr):
    sys.exit(f"gls: --plant {net}: driven by a plain net ({expr}), not by a gate")
text = pat.sub(lambda m: m.group(1) + "~(" + m.group(2) + ");", text, count=1)
open(dst, "w").write(text)
print(f"gls: planted: assign {net} = {expr};  ->  assign {net} = ~({expr});")
EOF
  then
    exit 1
  fi
fi
mv "$NET.tmp" "$NET"
cells=$(sed -n 's/^ *Number of cells: *\([0-9]*\).*/\1/p' "$OUT/${TOP}_gl.log" | tail -1)
echo "gls: $NET (${cells:-?} generic cells): synth.sh generic flow ${t_synth} s, flatten + write_verilog ${t_write} s"
exit 0
