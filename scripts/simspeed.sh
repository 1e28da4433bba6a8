#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# simspeed.sh: build omu-sim variants (Verilator and compiler options) outside CMake and
# measure them side by side on the same input (docs/simulator-speed.md).
#
#   scripts/simspeed.sh build NAME [VERILATOR_ARGS...]
#       Verilates omu_top (rtl/omu.f, lint/omu.vlt, -GRows=$ROWS) with the given arguments
#       into $OUT/NAME/vl and links $OUT/NAME/omu-sim from harness/tools/omu_sim.cpp and the
#       harness libraries of a configured and built $BUILD (cmake --build build --target
#       omu-sim). Environment:
#         OPT      compiler flags of the verilated model   (default: -O2 -g, as CMake's
#                  RelWithDebInfo builds it)
#         HOSTOPT  compiler flags of omu_sim.cpp          (default: -O2 -g)
#         HOSTDEFS extra -D flags for omu_sim.cpp (harness experiments)
#         PROFILE  1: compile and link with -pg (gprof, verilator_profcfunc)
#         LDOPT    extra flags of the final link (e.g. -fprofile-generate for a PGO experiment)
#         RTL      tree whose rtl/ and lint/ are verilated (default: this one)
#       "base" with no arguments reproduces the CMake build's arguments:
#         --assert --x-assign unique --x-initial unique --trace-fst --trace-structs
#   scripts/simspeed.sh run NAME INPUT [omu-sim args...]
#       Runs $OUT/NAME/omu-sim INPUT -q --check none (unless given) and prints one line:
#       name, cycles, voxel updates, nodes, user CPU s, simulated cycles per CPU second and per
#       wall second of the simulation (sim_wall_s of the JSON report).
#   scripts/simspeed.sh callgrind NAME INPUT [omu-sim args...]
#       The same run under callgrind, instructions counted only inside drive_workload() (the
#       scans, not the start-up or the map walk); prints Ir and Ir per simulated cycle.
#
# Other engineers share the 2 cores: prefer the callgrind instruction counts (repeatable) and
# repeat timings.
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
# RTL: the tree whose rtl/ and lint/omu.vlt are verilated (an RTL experiment in another
# checkout); the harness always comes from ROOT.
RTL=${RTL:-$ROOT}
BUILD=${BUILD:-$ROOT/build}
OUT=${OUT:-/tmp/omu-simspeed}
ROWS=${ROWS:-16384}
OPT=${OPT:--O2 -g}
HOSTOPT=${HOSTOPT:--O2 -g}
HOSTDEFS=${HOSTDEFS:-}
PROFILE=${PROFILE:-0}
LDOPT=${LDOPT:-}
BASE_ARGS=(--assert --x-assign unique --x-initial unique --trace-fst --trace-structs)

die() { echo "simspeed.sh: $*" >&2; exit 2; }

rtl_sources() {
  local line
  while IFS= read -r line; do
    line=${line%%//*}
    line=$(echo "$line" | xargs)
    [[ -z $line || $line == +incdir+* ]] && continue
    echo "$RTL/$line"
  done <"$RTL/rtl/omu.f"
}

# link_host DIR VLDIR: compiles harness/tools/omu_sim.cpp against the model in VLDIR and
# links DIR/omu-sim.
link_host() {
  local dir=$1 vl=$2
  local pg=""
  [[ $PROFILE == 1 ]] && pg="-pg"
  local globals
  globals=$(sed -n '/^VM_GLOBAL_FAST/,/^$/p' "$vl/Vomu_top_classes.mk" | grep -v VM_GLOBAL |
    tr -d '\\\t ' | grep -v '^$' | sed 's/$/.o/' | tr '\n' ' ')
  local trace fst
  trace=$(grep -c '^--trace' "$vl/../verilator_args" || true)
  fst=$(grep -c '^--trace-fst' "$vl/../verilator_args" || true)
  local defs=(-DVM_COVERAGE=0 -DVM_SC=0 -DVM_TRACE=$((trace > 0 ? 1 : 0)) -DVM_TRACE_FST=$((fst > 0 ? 1 : 0))
    -DVM_TRACE_VCD=0 -DOMU_PARAM_ROWS="$ROWS" -DOMU_SIM_DEFAULT_INPUT="\"$ROOT/data/scan.dat.bz2\"" -DFMT_SHARED)
  # shellcheck disable=SC2086
  ccache g++ -std=gnu++17 $HOSTOPT $pg -DNDEBUG "${defs[@]}" $HOSTDEFS -I"$vl" \
    -I/usr/share/verilator/include -I/usr/share/verilator/include/vltstd -I"$ROOT/harness/include" \
    -c "$ROOT/harness/tools/omu_sim.cpp" -o "$dir/omu_sim.o"
  # The libraries and link line of CMake's omu-sim, with this variant's model.
  local link
  link=$(sed -e 's#^.*-o \.\./omu-sim ##' "$BUILD/harness/CMakeFiles/omu-sim.dir/link.txt" |
    tr ' ' '\n' | grep -v -e 'omu-sim_vl' -e '^$' -e 'omu_sim.cpp.o' -e 'verilated' |
    sed -e "s#^lib\(omu_[a-z]*\)\.a#$BUILD/harness/lib\1.a#" | tr '\n' ' ')
  # shellcheck disable=SC2086
  (cd "$vl" && g++ $pg $LDOPT -o "$dir/omu-sim" "$dir/omu_sim.o" Vomu_top__ALL.a $globals $link -lz -pthread)
}

cmd_build() {
  local name=$1; shift
  local vargs=("$@")
  [[ $name == base && ${#vargs[@]} -eq 0 ]] && vargs=("${BASE_ARGS[@]}")
  [[ -f $BUILD/harness/libomu_vsim.a ]] || die "$BUILD is not built (cmake --build $BUILD --target omu-sim)"
  local dir=$OUT/$name
  rm -rf "$dir" && mkdir -p "$dir/vl"
  printf '%s\n' "${vargs[@]}" >"$dir/verilator_args"
  echo "OPT=$OPT HOSTOPT=$HOSTOPT HOSTDEFS=$HOSTDEFS PROFILE=$PROFILE LDOPT=$LDOPT RTL=$RTL" >"$dir/flags"
  local pg=""
  [[ $PROFILE == 1 ]] && pg="-pg"
  # shellcheck disable=SC2046
  verilator --cc --prefix Vomu_top --top omu_top --Mdir "$dir/vl" -Wall -Wno-fatal \
    -y "$RTL/rtl" -I"$RTL/rtl" -GRows="$ROWS" "${vargs[@]}" \
    "$RTL/lint/omu.vlt" $(rtl_sources) >"$dir/verilate.log" 2>&1 ||
    { cat "$dir/verilate.log"; die "verilator failed"; }
  # The generated makefile builds Vomu_top__ALL.a and the runtime objects (VM_GLOBAL_FAST of
  # Vomu_top_classes.mk); OPT_* carry the flags.
  local globals
  globals=$(sed -n '/^VM_GLOBAL_FAST/,/^$/p' "$dir/vl/Vomu_top_classes.mk" | grep -v VM_GLOBAL |
    tr -d '\\\t ' | grep -v '^$' | sed 's/$/.o/' | tr '\n' ' ')
  # shellcheck disable=SC2086
  make -C "$dir/vl" -f Vomu_top.mk -j2 OBJCACHE=ccache \
    OPT_FAST="$OPT $pg" OPT_SLOW="$OPT $pg" OPT_GLOBAL="$OPT $pg" \
    Vomu_top__ALL.a $globals >"$dir/make.log" 2>&1 ||
    { tail -30 "$dir/make.log"; die "make failed"; }
  link_host "$dir" "$dir/vl"
  echo "built $dir/omu-sim (${vargs[*]}; OPT=$OPT)"
}

# host NAME FROM: a new variant NAME with FROM's verilated model and omu_sim.cpp compiled again
# (HOSTOPT, HOSTDEFS, the harness headers as they are now in the work tree).
cmd_host() {
  local name=$1 from=$2
  local dir=$OUT/$name src=$OUT/$from
  [[ -d $src/vl ]] || die "no $src/vl (simspeed.sh build $from first)"
  rm -rf "$dir" && mkdir -p "$dir"
  cp "$src/verilator_args" "$dir/verilator_args"
  echo "model of $from; OPT=$(cat "$src/flags") HOSTOPT=$HOSTOPT HOSTDEFS=$HOSTDEFS" >"$dir/flags"
  link_host "$dir" "$src/vl"
  echo "built $dir/omu-sim (model of $from, HOSTOPT=$HOSTOPT HOSTDEFS=$HOSTDEFS)"
}

json_field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d[sys.argv[2]])" "$1" "$2"; }

cmd_run() {
  local name=$1 input=$2; shift 2
  local dir=$OUT/$name bin=$OUT/$name/omu-sim
  [[ -x $bin ]] || die "no $bin (simspeed.sh build $name first)"
  local extra=("$@")
  [[ " ${extra[*]} " == *" --check "* ]] || extra+=(--check none)
  local json tfile
  json=$(mktemp "$dir/run.XXXXXX.json")
  tfile=$(mktemp "$dir/time.XXXXXX")
  (cd "$dir" && /usr/bin/time -f '%U %S %e' -o "$tfile" "$bin" "$input" -q --json "$json" "${extra[@]}" >/dev/null)
  read -r user sys wall <"$tfile"
  local cyc upd nodes simw
  cyc=$(json_field "$json" cycles)
  upd=$(json_field "$json" voxel_updates)
  nodes=$(json_field "$json" nodes)
  simw=$(json_field "$json" sim_wall_s)
  python3 - "$name" "$cyc" "$upd" "$nodes" "$user" "$sys" "$wall" "$simw" "$(basename "$input")" <<'EOF'
import sys
n, cyc, upd, nodes, user, sysm, wall, simw, inp = sys.argv[1:]
cyc, user, wall, simw = int(cyc), float(user), float(wall), float(simw)
print(f"{n:24s} {inp:16s} cycles {cyc} updates {upd} nodes {nodes} user {user:.1f} s wall {wall:.1f} s "
      f"sim_wall {simw:.1f} s -> {cyc/simw/1e3:.0f} k cycles/s (sim wall), {cyc/user/1e3:.0f} k cycles/s (all user CPU)")
EOF
  rm -f "$tfile"
}

cmd_callgrind() {
  local name=$1 input=$2; shift 2
  local dir=$OUT/$name bin=$OUT/$name/omu-sim
  [[ -x $bin ]] || die "no $bin (simspeed.sh build $name first)"
  local extra=("$@")
  [[ " ${extra[*]} " == *" --check "* ]] || extra+=(--check none)
  local tag
  tag=$(basename "$input" | tr -c 'A-Za-z0-9_\n' '_')
  local cg=$dir/callgrind.$tag.out json=$dir/callgrind.$tag.json
  (cd "$dir" && valgrind --tool=callgrind --callgrind-out-file="$cg" \
    --toggle-collect='*drive_workload*' "$bin" "$input" -q --json "$json" "${extra[@]}" \
    >"$dir/callgrind.$tag.log" 2>&1)
  local ir cyc
  ir=$(grep -m1 '^summary:' "$cg" | awk '{print $2}')
  cyc=$(json_field "$json" cycles)
  echo "$name $(basename "$input") cycles $cyc Ir $ir Ir/cycle $((ir / cyc)) ($cg)"
}

[[ $# -ge 1 ]] || die "usage: simspeed.sh build|run|callgrind ..."
cmd=$1; shift
case $cmd in
  host) [[ $# -eq 2 ]] || die "host NAME FROM"; cmd_host "$@" ;;
  build) [[ $# -ge 1 ]] || die "build NAME [VERILATOR_ARGS...]"; cmd_build "$@" ;;
  run) [[ $# -ge 2 ]] || die "run NAME INPUT [args]"; cmd_run "$@" ;;
  callgrind) [[ $# -ge 2 ]] || die "callgrind NAME INPUT [args]"; cmd_callgrind "$@" ;;
  *) die "unknown command $cmd" ;;
esac
