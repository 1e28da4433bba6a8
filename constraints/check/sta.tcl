# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
# OpenSTA script of constraints/check/run_sta.sh (env: OMU_STA_LIB, OMU_STA_NETLIST, OMU_STA_SDC)
read_liberty $::env(OMU_STA_LIB)
read_verilog $::env(OMU_STA_NETLIST)
link_design omu_top
read_sdc $::env(OMU_STA_SDC)
puts "=== check_setup"
check_setup -verbose
puts "=== paths from rst_ni (expected: none, false path)"
report_checks -from [get_ports rst_ni] -digits 3
puts "=== worst recovery/removal path (asynchronous resets driven by logic, if any)"
report_checks -path_group **async_default** -path_delay max -digits 3
report_checks -path_group **async_default** -path_delay min -digits 3
puts "=== worst setup path (unit delays: NOT a timing estimate, see run_sta.sh)"
report_checks -path_group clk_i -path_delay max -digits 3
puts "=== worst input and output paths"
report_checks -from [all_inputs] -path_delay max -digits 3
report_checks -to [all_outputs] -path_delay max -digits 3
report_wns
report_tns
