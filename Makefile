# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# The front door of OMU.
#   make deps    install every Debian package the project uses (non-interactive, idempotent)
#   make         configure and build (build/)
#   make test    run all tests (ctest)
#   make lint    Verilator --lint-only -Wall over all RTL, zero warnings
#   make synth   Yosys synthesis checks, generic + Xilinx 7-series reports, logic depth (build/synth/)
#   make formal  formal proofs with yosys-smtbmc + z3, and their planted bugs (build/formal/)
#   make export-filelist   the RTL file list for another tool (docs/integration.md)
#   make gls     gate-level simulation of omu_pe over the whole real-scan octant (long; ctest
#                runs a 40,000-update window of it: verif/gls/, docs/verification.md)
#   make gls-top gate-level simulation of omu_top on points of the embedded scan (long: Yosys
#                ~10 minutes, the model ~35 minutes of CPU to compile; not in make or make test)
#   make bench   benchmarks on the paper's environments (long; never part of make test):
#                writes docs/performance.md and docs/perf/*.png (scripts/bench.sh)
#   make soak    the soak: 10^8 voxel updates each through omu_pe, omu_core and omu_top against
#                the models and OctoMap (hours; never part of make test, which runs a slice):
#                writes BUILD/soak/report.txt (scripts/soak.sh, docs/verification.md)
#   make coverage  testbenches with Verilator coverage in build-cov/, ctest, line/toggle/cover-point
#                report (scripts/coverage.sh, docs/coverage.md; long, never part of make test)
#   make clean   remove build/

BUILD   ?= build
JOBS    ?= $(shell nproc)
CTEST_ARGS ?=

# Debian 12 packages. Keep in sync with docs/ (README "Set up"). z3: make formal; opensta: the
# SDC check (ctest checks.sta_asic_sdc); nlohmann-json3-dev, libcli11-dev: omu-sim's JSON and flags;
# lcov: make coverage; gnuplot-nox: the plots of make bench.
DEB_PKGS := build-essential cmake ccache python3 bzip2 \
            verilator yosys z3 opensta gtkwave \
            liboctomap-dev octomap-tools libpcl-dev libfmt-dev libgtest-dev \
            nlohmann-json3-dev libcli11-dev lcov gnuplot-nox

# Top modules linted on their own, in file-list order.
TOPS := omu_sram_1rw omu_fifo omu_ray_caster omu_regs omu_prune_stack omu_pe omu_core omu_top
# Synthesis (scripts/synth.sh, docs/synthesis.md): TOP:FLOW,... The mem flow runs for every
# block at its default parameters. The generic flow of omu_top already synthesizes
# omu_ray_caster, omu_regs and omu_pe with their default parameters, so their own generic
# runs would only repeat it. xilinx: omu_top with SYNTH_XILINX_PARAMS, checked against
# SYNTH_XILINX_PART. depth: logic-depth estimate of the PE, the DDA step, the float units of
# the ray caster front end and the AXI decode.
SYNTH_TOPS ?= omu_sram_1rw:mem,generic omu_fifo:mem,generic omu_fp_add:depth \
              omu_fp_mul:depth omu_ray_f2fix:depth omu_ray_dda:depth \
              omu_ray_caster:mem omu_regs:mem,depth omu_prune_stack:mem,generic \
              omu_pe:mem,depth omu_top:mem,generic,xilinx
# Reduced-memory FPGA configuration: 8 PEs x (8 banks 2048x64 + stack 2048x11) = 264 BRAM36.
# Checked against an XC7K410T: with the path-cached PEs the design needs more LUTs than an
# XC7A200T has, and with the leaf's parent in the PE's decision cycle (2026-12-25) 0.7 % more
# than an XC7K325T has, by Yosys's mapping (docs/synthesis.md, "FPGA").
SYNTH_XILINX_PARAMS ?= Rows=2048
SYNTH_XILINX_PART ?= xc7k410t
# make export-filelist: FILELIST_FORMAT f | tcl-vivado | yosys; FILELIST_SRAM model | xpm |
# asic | blackbox (what sits behind omu_sram_1rw); written to FILELIST_OUT; FILELIST_ARGS
# adds options of scripts/export_filelist.py (--relative, --macro-model, --top T, --define D).
FILELIST_FORMAT ?= f
FILELIST_SRAM ?= model
FILELIST_OUT ?= $(BUILD)/omu_$(FILELIST_SRAM).$(if $(filter tcl-vivado,$(FILELIST_FORMAT)),tcl,$(if $(filter yosys,$(FILELIST_FORMAT)),ys,f))

VERILATOR ?= verilator
LINT_FLAGS := --lint-only -Wall --assert lint/omu.vlt -f rtl/omu.f

.PHONY: all build deps test lint synth formal export-filelist bench soak coverage clean gls gls-top

all: build

deps:
	@if [ "$$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi; \
	missing=$$(dpkg-query -W -f='$${Package} $${Status}\n' $(DEB_PKGS) 2>/dev/null | grep -c 'install ok installed'); \
	if [ "$$missing" -eq "$(words $(DEB_PKGS))" ]; then \
	  echo "make deps: all $(words $(DEB_PKGS)) packages already installed"; \
	else \
	  $$SUDO apt-get update && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y --no-install-recommends $(DEB_PKGS); \
	fi
	$(MAKE) build

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

# scripts/cmake_build.sh retries a failed build once: the first build after an RTL change that
# makes Verilator split a model into other files links a stale file list (see the script).
build: $(BUILD)/CMakeCache.txt
	scripts/cmake_build.sh $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

lint:
	@set -e; for t in $(TOPS); do \
	  echo "lint $$t"; \
	  $(VERILATOR) $(LINT_FLAGS) --top-module $$t; \
	done; echo "lint: 0 warnings ($(words $(TOPS)) tops)"

synth:
	SYNTH_XILINX_PARAMS="$(SYNTH_XILINX_PARAMS)" SYNTH_XILINX_PART="$(SYNTH_XILINX_PART)" \
	  scripts/synth.sh $(BUILD)/synth $(SYNTH_TOPS)

formal:
	verif/formal/run.sh -k -o $(BUILD)/formal

export-filelist:
	@mkdir -p $(dir $(FILELIST_OUT))
	python3 scripts/export_filelist.py --format $(FILELIST_FORMAT) --sram $(FILELIST_SRAM) \
	  $(FILELIST_ARGS) -o $(FILELIST_OUT)
	@echo "export-filelist: $(FILELIST_OUT)"

gls: build
	OMU_GLS_WINDOW=0x7fffffff $(BUILD)/verif/gls/test_pe_gls --gtest_filter='PeGls.RealScan*'

gls-top: $(BUILD)/CMakeCache.txt
	scripts/cmake_build.sh $(BUILD) -j $(JOBS) --target test_top_gls
	$(BUILD)/verif/gls/test_top_gls

bench: $(BUILD)/CMakeCache.txt
	scripts/bench.sh $(BUILD)

soak: $(BUILD)/CMakeCache.txt
	scripts/soak.sh $(BUILD)

# Its own build directory (-DOMU_COVERAGE=ON), so build/ is untouched.
COV_BUILD ?= build-cov
coverage:
	JOBS=$(JOBS) scripts/coverage.sh $(COV_BUILD)

clean:
	rm -rf $(BUILD)
