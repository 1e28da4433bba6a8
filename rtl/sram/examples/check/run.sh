#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# rtl/sram/examples/check/run.sh [WORKDIR]: simulate the ASIC example
# (rtl/sram/examples/omu_sram_1rw_asic.sv over sram_sp_4096x64.sv) against the behavioural
# model rtl/sram/omu_sram_1rw_synth.sv, with Verilator, in the shapes OMU uses (banks
# Rows x 64, prune stacks Rows x log2(Rows)) and odd ones (several macro rows, a partial
# last column). Needs verilator and a C++ compiler (make deps); uses ccache when present
# (OBJCACHE). VERILATOR=PATH picks the verilator program. Exit 1 on any mismatch or build
# error. ctest runs this as checks.sram_asic_example (cmake/checks.cmake).
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../../../.." && pwd)
VERILATOR=${VERILATOR:-verilator}
WORK=${1:-$(mktemp -d /tmp/omu-sram-check.XXXXXX)}
mkdir -p "$WORK"
if [ -z "${OBJCACHE+x}" ] && command -v ccache >/dev/null; then export OBJCACHE=ccache; fi
EX="$ROOT/rtl/sram/examples"
sed -e 's/module omu_sram_1rw_synth/module ref_sram/' -e 's/endmodule : omu_sram_1rw_synth/endmodule : ref_sram/' \
  "$ROOT/rtl/sram/omu_sram_1rw_synth.sv" > "$WORK/ref_sram.sv"
grep -q '^module ref_sram' "$WORK/ref_sram.sv" ||
  { echo "sram check: could not rename the behavioural model (module line changed?)"; exit 1; }
for shape in 4096x64 4096x12 2048x64 2048x11 8192x64 12288x64 10240x100; do
  d=${shape%x*} w=${shape#*x}
  rm -rf "$WORK/obj_$shape"
  "$VERILATOR" --binary --timing -Wall -Wno-DECLFILENAME -GDepth="$d" -GWidth="$w" \
    --top-module tb_sram_equiv -Mdir "$WORK/obj_$shape" -o tb \
    "$HERE/tb_sram_equiv.sv" "$WORK/ref_sram.sv" "$EX/sram_sp_4096x64.sv" "$EX/omu_sram_1rw_asic.sv" \
    > "$WORK/build_$shape.log" 2>&1 || { cat "$WORK/build_$shape.log"; echo "sram check: FAIL: $shape does not build"; exit 1; }
  "$WORK/obj_$shape/tb" > "$WORK/run_$shape.log" 2>&1 ||
    { cat "$WORK/run_$shape.log"; echo "sram check: FAIL: $shape"; exit 1; }
  grep -v '\$finish' "$WORK/run_$shape.log"
done
echo "sram check: the ASIC example equals the behavioural model in every shape (work dir $WORK)"
