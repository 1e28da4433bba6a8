#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# constraints/check/run_sta.sh [GENERIC.json] [WORKDIR]: check constraints/omu_asic.sdc in a
# real STA tool. Reads the generic netlist of `make synth` (default build/synth/
# omu_top_generic.json), maps it onto omu_unit.lib (a UNIT-DELAY library: every generic gate
# 12 ps, flop clock-to-Q 35 ps, SRAM access 350 ps / setup 100 ps, the SDC's assumption A5)
# with Yosys, and runs OpenSTA (Debian package opensta, in make deps) with the SDC. Exit 1
# unless:
#   - the SDC reads without error against omu_top's ports;
#   - check_setup finds no unclocked or unconstrained path except the two constant outputs and
#     the constant-0 bits of the PEs' bank write data (a node word's pointer above log2(Rows));
#   - no path starts at rst_ni (the false path of A3);
#   - if a flip-flop has its asynchronous reset/set pin driven by logic rather than by the
#     rst_ni port (counted by Yosys, unit_netlist.py), STA reports recovery and removal
#     checks; if there is none, STA reports no recovery/removal path at all.
#     OMU_STA_ONLY_RST_NI=1 also fails if there is any (the rule that rst_ni is the only
#     asynchronous reset, docs/style.md rule 14).
# Exit 2 on a setup problem (no netlist, no sta).
#
# The netlist must be newer than every file of the synthesis (rtl/omu.f and the files it
# names, rtl/*.svh, scripts/synth.sh, scripts/synth_report.py). If it is missing or older:
# with OMU_STA_SYNTH_DIR=DIR set, the script makes its own with
# `scripts/synth.sh DIR omu_top:generic` (about 4-8 minutes on 2 cores) and uses
# DIR/omu_top_generic.json; without it, exit 2 ("run make synth"). The unit-delay netlist in
# WORKDIR is reused while it is newer than the generic one. OMU_STA_SDC=FILE checks another
# SDC. ctest runs this as checks.sta_asic_sdc (cmake/checks.cmake).
#
# The slacks it prints are NOT a timing estimate: the generic netlist is area-mapped (ABC's
# default script), and the library has no loads or wires. The depth estimate is the depth
# flow of make synth (docs/synthesis.md).
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
JSON=${1:-$ROOT/build/synth/omu_top_generic.json}
WORK=${2:-$(mktemp -d /tmp/omu-sta.XXXXXX)}
command -v sta >/dev/null || { echo "run_sta: OpenSTA 'sta' not found (make deps, or apt-get install opensta)" >&2; exit 2; }
command -v yosys >/dev/null || { echo "run_sta: yosys not found (make deps)" >&2; exit 2; }
mkdir -p "$WORK"

# --- the generic netlist: make synth's, if it is up to date -------------------------------
synth_sources() {
  echo "$ROOT/rtl/omu.f" "$ROOT/scripts/synth.sh" "$ROOT/scripts/synth_report.py"
  ls "$ROOT"/rtl/*.svh
  sed -e 's#//.*##' -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' "$ROOT/rtl/omu.f" |
    grep -v -e '^$' -e '^+' | sed "s#^#$ROOT/#"
}
stale_source() {  # prints the first synthesis source newer than $1 (nothing: up to date)
  local f
  for f in $(synth_sources); do
    [ -f "$f" ] || { echo "$f (missing)"; return; }
    [ "$1" -nt "$f" ] || { echo "$f"; return; }
  done
}
why=""
if [ ! -f "$JSON" ]; then
  why="$JSON not found"
else
  newer=$(stale_source "$JSON")
  [ -z "$newer" ] || why="$JSON is older than $newer"
fi
if [ -n "$why" ]; then
  if [ -z "${OMU_STA_SYNTH_DIR:-}" ]; then
    echo "run_sta: $why (run make synth first)" >&2
    exit 2
  fi
  JSON=$OMU_STA_SYNTH_DIR/omu_top_generic.json
  if [ -f "$JSON" ] && [ -z "$(stale_source "$JSON")" ]; then
    echo "run_sta: $why; using $JSON"
  else
    echo "run_sta: $why; synthesizing omu_top (generic flow) into $OMU_STA_SYNTH_DIR"
    t0=$(date +%s)
    "$ROOT/scripts/synth.sh" "$OMU_STA_SYNTH_DIR" omu_top:generic > "$WORK/synth.log" 2>&1 ||
      { tail -20 "$WORK/synth.log"; echo "run_sta: FAIL: the synthesis failed (log $WORK/synth.log)"; exit 1; }
    echo "run_sta: synthesized in $(( $(date +%s) - t0 )) s"
  fi
fi

# --- unit-delay netlist (Yosys) -----------------------------------------------------------
UNIT=$WORK/omu_top_unit.v
if [ -f "$UNIT" ] && [ "$UNIT" -nt "$JSON" ] && [ "$UNIT" -nt "$HERE/unit_netlist.py" ] &&
   [ -f "$WORK/async_resets_all.txt" ] && [ -f "$WORK/async_resets_rst_ni.txt" ]; then
  echo "run_sta: reusing $UNIT (newer than $JSON)"
else
  rm -f "$UNIT"
  python3 "$HERE/unit_netlist.py" "$JSON" "$UNIT.tmp" "$WORK" > "$WORK/convert.ys"
  yosys -q -l "$WORK/convert.log" -s "$WORK/convert.ys" > /dev/null
  mv "$UNIT.tmp" "$UNIT"
fi
count() { sed -n 's/^\([0-9][0-9]*\) objects\.$/\1/p' "$1" | tail -1; }
async_all=$(count "$WORK/async_resets_all.txt")
async_port=$(count "$WORK/async_resets_rst_ni.txt")
[ -n "$async_all" ] && [ -n "$async_port" ] || { echo "run_sta: no reset counts from Yosys (see $WORK/convert.log)" >&2; exit 2; }
async_logic=$(( async_all - async_port ))

# --- OpenSTA --------------------------------------------------------------------------------
OMU_STA_LIB="$HERE/omu_unit.lib" OMU_STA_NETLIST="$UNIT" \
  OMU_STA_SDC="${OMU_STA_SDC:-$ROOT/constraints/omu_asic.sdc}" sta -exit "$HERE/sta.tcl" > "$WORK/sta.log" 2>&1 ||
  sta_rc=$?
rc=0
err() { echo "run_sta: $*"; rc=1; }
[ "${sta_rc:-0}" = 0 ] || err "OpenSTA exited with status $sta_rc"
grep -q "^Error" "$WORK/sta.log" && err "OpenSTA errors: $(grep '^Error' "$WORK/sta.log" | head -3)"
setup=$(sed -n '/^=== check_setup/,/^=== paths from rst_ni/p' "$WORK/sta.log" | sed '1d;$d')
# The PEs' bank write data above the pointer width is constant 0 (omu_pe keeps log2(Rows)
# pointer bits): unconstrained endpoints wdata_i[63:32+log2(Rows)] of every bank macro,
# accepted with the count that goes with them, the same bits in each of the 64 banks.
ptr_re='^  u_core\.gen_pe\[[0-9]+\]\.u_pe\.gen_bank\[[0-9]+\]\.u_bank\.u_macro/wdata_i\[(3[2-9]|[4-5][0-9]|6[0-3])\]$'
ptr_const=$(echo "$setup" | grep -c -E "$ptr_re" || true)
want=$((2 + ptr_const))
unexpected=$(echo "$setup" | grep -v -E "^Warning: There are $want unconstrained endpoints\.\$" |
  grep -v -E '^  s_axil_(b|r)resp\[0\]$' | grep -v -E "$ptr_re" | grep -v '^$' || true)
[ $((ptr_const % 64)) = 0 ] || err "check_setup: $ptr_const constant pointer bits, not the same in every bank"
# No `echo | grep -q` under pipefail: grep -q stops reading at its first match, and echo of a
# list longer than a pipe buffer (1,282 lines here) then fails with SIGPIPE: a false FAIL.
[ "$ptr_const" = 0 ] || grep -q -E 'u_macro/wdata_i\[63\]$' <<< "$setup" ||
  err "check_setup: constant pointer bits not at the top"
[ -z "$unexpected" ] || err "check_setup: $unexpected"
rst_paths=$(sed -n '/^=== paths from rst_ni/,/^===/p' "$WORK/sta.log")
grep -q "No paths found" <<< "$rst_paths" || err "paths start at rst_ni"
recovery=$(sed -n '/^=== worst recovery/,/^=== worst setup/p' "$WORK/sta.log")
if [ "$async_logic" -gt 0 ]; then
  grep -q "recovery check" <<< "$recovery" || err "$async_logic flops have a reset from logic, but no recovery check"
  grep -q "removal check" <<< "$recovery" || err "$async_logic flops have a reset from logic, but no removal check"
  [ "${OMU_STA_ONLY_RST_NI:-0}" = 0 ] ||
    err "$async_logic flops have an asynchronous reset/set driven by logic (OMU_STA_ONLY_RST_NI: rst_ni must be the only one)"
else
  grep -q -E "recovery check|removal check" <<< "$recovery" &&
    err "recovery/removal paths although every asynchronous reset/set comes from rst_ni"
fi
echo "check_setup: ${setup:-clean}"
echo "asynchronous reset/set pins: $async_all flops; $async_port from the rst_ni port (false path, A3)," \
     "$async_logic from logic (recovery/removal timed, A4)"
grep -E "^(wns|tns)" "$WORK/sta.log" | tr '\n' ' '; echo "(unit delays, not an estimate)"
echo "run_sta: $([ $rc = 0 ] && echo ok || echo FAIL); log $WORK/sta.log"
exit $rc
