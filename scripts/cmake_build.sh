#!/usr/bin/env bash
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# cmake_build.sh BUILD_DIR [cmake --build options...]: cmake --build, retried once.
# When an RTL change makes Verilator split a model into other files, the first build after it
# links the stale file list and the files of the old split still on disk (e.g. "multiple
# definition of ..._eval_stl"): Verilator's CMake integration re-reads a model's file list only
# when CMake configures again, which that target's failed build triggers. So the first build
# keeps going past errors (-k: every such target gets its new list) and a failure is retried
# once; a real error fails the second time too. Used by the Makefile's build target and by
# scripts/bench.sh, soak.sh and coverage.sh.
set -uo pipefail
[ $# -ge 1 ] || { echo "usage: cmake_build.sh BUILD_DIR [cmake --build options...]" >&2; exit 2; }
dir=$1; shift
cmake --build "$dir" "$@" -- -k && exit 0
echo "cmake_build.sh: retrying once (a verilated model's file list may have changed; see the script)" >&2
cmake --build "$dir" "$@"
