# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# The front door of OMU.
#   make deps    install every Debian package the project uses (non-interactive, idempotent)
#   make         configure and build (build/)
#   make test    run all tests (ctest)
#   make lint    Verilator --lint-only -Wall over all RTL, zero warnings
#   make synth   Yosys synthesis checks and cell/memory summary (build/synth/)
#   make clean   remove build/

BUILD   ?= build
JOBS    ?= $(shell nproc)
CTEST_ARGS ?=

# Debian 12 packages. Keep in sync with docs/ (README "Set up").
DEB_PKGS := build-essential cmake ccache python3 bzip2 \
            verilator yosys gtkwave \
            liboctomap-dev octomap-tools libpcl-dev libfmt-dev libgtest-dev

# Top modules linted on their own, in file-list order. SYNTH_TOPS get both synthesis flows;
# omu_top (which contains all of them) gets the memory-inference flow only (see synth).
TOPS := omu_sram_1rw omu_fifo omu_ray_caster omu_regs omu_prune_stack omu_pe omu_core omu_top
SYNTH_TOPS ?= omu_sram_1rw omu_fifo omu_ray_caster omu_regs omu_prune_stack omu_pe omu_core

VERILATOR ?= verilator
LINT_FLAGS := --lint-only -Wall --assert lint/omu.vlt -f rtl/omu.f

.PHONY: all build deps test lint synth clean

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

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

lint:
	@set -e; for t in $(TOPS); do \
	  echo "lint $$t"; \
	  $(VERILATOR) $(LINT_FLAGS) --top-module $$t; \
	done; echo "lint: 0 warnings ($(words $(TOPS)) tops)"

synth:
	scripts/synth.sh $(BUILD)/synth $(SYNTH_TOPS)
	# The whole top: the memory-inference flow (reads everything, infers every bank as a
	# memory, no latches or loops); its generic flow takes over 5 minutes on 2 cores.
	SYNTH_FLOWS=mem scripts/synth.sh $(BUILD)/synth_top omu_top

clean:
	rm -rf $(BUILD)
