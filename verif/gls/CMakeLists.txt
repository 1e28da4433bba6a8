# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# Gate-level simulation (docs/verification.md "Gate-level simulation"):
#   1. scripts/gls_netlist.sh: make synth's generic flow of the top, flattened, renamed
#      <top>_gl, as Verilog; for omu_pe also the same netlist with one gate complemented
#      (OMU_GLS_PLANT). Re-run whenever an RTL file, the file list or one of the scripts changes.
#   2. Verilator, at build time (the netlist does not exist when CMake configures, so this is
#      not omu_verilate): the wrapper <top>_gls (RTL + netlist + comparison) with the SRAM
#      model omu_sram_1rw_macro.sv on both sides (OMU_SRAM_BLACKBOX), the options of
#      omu_verilate (assertions, -Wall, random initial state, FST), built into a static
#      library by Verilator's own make (--build), through ccache when there is one.
#   3. test_pe_gls (in `make` and ctest): both omu_pe models, the netlist and the planted one.
#      test_top_gls (not in `make` or ctest: the omu_top netlist takes Yosys ~10 minutes):
#      `make gls-top`.

set(OMU_GLS_PLANT "stk_pop" CACHE STRING
    "The net whose driving gate the planted netlist complements (scripts/gls_netlist.sh --plant)")
# The default of the uncached PE, gone with its rewrite: a build directory configured before it
# still has it in its cache.
if(OMU_GLS_PLANT STREQUAL "path_word_val[16]")
  set(OMU_GLS_PLANT "stk_pop" CACHE STRING
      "The net whose driving gate the planted netlist complements (scripts/gls_netlist.sh --plant)" FORCE)
endif()
set(OMU_GLS_WINDOW 40000 CACHE STRING
    "Updates of the real-scan window of PeGls.RealScanStreamMatchesRtlAndModel (CI budget; env OMU_GLS_WINDOW overrides)")

find_program(OMU_VERILATOR verilator REQUIRED)
find_program(OMU_YOSYS yosys REQUIRED)

set(_gls_net ${CMAKE_CURRENT_BINARY_DIR}/netlist)
set(_gls_deps ${OMU_RTL_SOURCES} ${CMAKE_SOURCE_DIR}/rtl/omu.f ${CMAKE_SOURCE_DIR}/scripts/gls_netlist.sh
    ${CMAKE_SOURCE_DIR}/scripts/synth.sh ${CMAKE_SOURCE_DIR}/scripts/synth_report.py)
add_custom_command(
  OUTPUT ${_gls_net}/omu_pe_gl.v ${_gls_net}/planted/omu_pe_gl.v
  COMMAND ${CMAKE_COMMAND} -E env YOSYS=${OMU_YOSYS} SYNTH_JOBS=1
          ${CMAKE_SOURCE_DIR}/scripts/gls_netlist.sh ${_gls_net} omu_pe --plant ${OMU_GLS_PLANT}
  DEPENDS ${_gls_deps}
  COMMENT "Yosys: generic netlist of omu_pe for the gate-level simulation (scripts/gls_netlist.sh)"
  VERBATIM)
# One target runs Yosys; the models depend on it (two targets may not both run the command).
add_custom_target(omu_pe_gl_netlist DEPENDS ${_gls_net}/omu_pe_gl.v ${_gls_net}/planted/omu_pe_gl.v)
add_custom_command(
  OUTPUT ${_gls_net}/top/omu_top_gl.v
  COMMAND ${CMAKE_COMMAND} -E env YOSYS=${OMU_YOSYS} SYNTH_JOBS=1
          ${CMAKE_SOURCE_DIR}/scripts/gls_netlist.sh ${_gls_net}/top omu_top
  DEPENDS ${_gls_deps}
  COMMENT "Yosys: generic netlist of omu_top for the gate-level simulation (about 10 minutes)"
  VERBATIM)
add_custom_target(omu_top_gl_netlist DEPENDS ${_gls_net}/top/omu_top_gl.v)

# The RTL of the file list, without the empty black box (the model below replaces it).
set(_gls_rtl ${OMU_RTL_SOURCES})
list(REMOVE_ITEM _gls_rtl ${CMAKE_SOURCE_DIR}/rtl/sram/omu_sram_1rw_macro.sv)
set(_gls_incs "")
foreach(_d IN LISTS OMU_RTL_INCDIRS)
  list(APPEND _gls_incs -I${_d})
endforeach()
set(_gls_makeflags "")
set(_gls_objcache "")
if(CCACHE_PROGRAM)
  set(_gls_objcache OBJCACHE=${CCACHE_PROGRAM})
  set(_gls_makeflags -MAKEFLAGS ${_gls_objcache})
endif()

# omu_gls_model(<prefix> TOP <wrapper> NETLIST <file> NETLIST_TARGET <target> [ARGS ...]
#               [RUNTIME] [OWN_JOBS]): verilates the wrapper verif/gls/<wrapper>.sv over <file>
# into <prefix>_vl/<prefix>__ALL.a, with RUNTIME also the Verilator run-time library
# <prefix>_vl/libverilated.a (make -f verilated_lib.mk; one per executable); target
# <prefix>_model builds them, after <target> (the netlist). Verilator's make inherits the
# build's MAKEFLAGS and then compiles one file at a time ("jobserver unavailable: using
# -j1"); OWN_JOBS drops them, so it runs its 2 jobs (for a model built on its own).
function(omu_gls_model prefix)
  cmake_parse_arguments(M "RUNTIME;OWN_JOBS" "TOP;NETLIST;NETLIST_TARGET" "ARGS" ${ARGN})
  set(_unset "")
  if(M_OWN_JOBS)
    set(_unset --unset=MAKEFLAGS --unset=MFLAGS --unset=MAKELEVEL)
  endif()
  set(_vdir ${CMAKE_CURRENT_BINARY_DIR}/${prefix}_vl)
  set(_rt_out "")
  set(_rt_cmd "")
  if(M_RUNTIME)
    set(_rt_out ${_vdir}/libverilated.a)
    set(_rt_cmd COMMAND ${CMAKE_COMMAND} -E env CCACHE_NOHASHDIR=1 CCACHE_BASEDIR=${CMAKE_BINARY_DIR}
        make -C ${_vdir} -f ${prefix}.mk -f ${CMAKE_CURRENT_SOURCE_DIR}/verilated_lib.mk
        ${_gls_objcache} libverilated.a)
  endif()
  set(_src ${CMAKE_SOURCE_DIR}/lint/omu.vlt ${CMAKE_CURRENT_SOURCE_DIR}/gls_netlist.vlt ${_gls_rtl}
      ${CMAKE_CURRENT_SOURCE_DIR}/omu_sram_1rw_macro.sv ${M_NETLIST}
      ${CMAKE_CURRENT_SOURCE_DIR}/${M_TOP}.sv)
  add_custom_command(
    OUTPUT ${_vdir}/${prefix}__ALL.a ${_vdir}/${prefix}.h ${_rt_out}
    COMMAND ${CMAKE_COMMAND} -E env ${_unset} CCACHE_NOHASHDIR=1 CCACHE_BASEDIR=${CMAKE_BINARY_DIR}
            CCACHE_SLOPPINESS=time_macros,include_file_mtime,include_file_ctime
            ${OMU_VERILATOR} --cc --build -j 2 --prefix ${prefix} --Mdir ${_vdir}
            --top-module ${M_TOP} ${M_ARGS}
            --assert -Wall --x-assign unique --x-initial unique --trace-fst --trace-structs
            -DOMU_SRAM_BLACKBOX ${_gls_incs} ${_gls_makeflags} ${_src}
    ${_rt_cmd}
    COMMAND ${CMAKE_COMMAND} -E touch ${_vdir}/${prefix}__ALL.a
    DEPENDS ${_src} ${CMAKE_CURRENT_SOURCE_DIR}/verilated_lib.mk
    COMMENT "Verilator: ${M_TOP} over ${M_NETLIST}"
    VERBATIM)
  add_custom_target(${prefix}_model DEPENDS ${_vdir}/${prefix}__ALL.a)
  add_dependencies(${prefix}_model ${M_NETLIST_TARGET})
endfunction()

# ---------------------------------------------------------------------------------------------
# omu_pe: in `make` and ctest
# ---------------------------------------------------------------------------------------------
omu_gls_model(Vomu_pe_gls TOP omu_pe_gls NETLIST ${_gls_net}/omu_pe_gl.v
  NETLIST_TARGET omu_pe_gl_netlist ARGS -GRows=4096 RUNTIME)
omu_gls_model(Vomu_pe_gls_planted TOP omu_pe_gls NETLIST ${_gls_net}/planted/omu_pe_gl.v
  NETLIST_TARGET omu_pe_gl_netlist ARGS -GRows=4096)

add_executable(test_pe_gls test_pe_gls.cpp gls_sram.cpp)
add_dependencies(test_pe_gls Vomu_pe_gls_model Vomu_pe_gls_planted_model)
target_include_directories(test_pe_gls PRIVATE ${CMAKE_SOURCE_DIR}/verif/pe
  ${CMAKE_CURRENT_BINARY_DIR}/Vomu_pe_gls_vl ${CMAKE_CURRENT_BINARY_DIR}/Vomu_pe_gls_planted_vl)
target_compile_definitions(test_pe_gls PRIVATE OMU_GLS_WINDOW=${OMU_GLS_WINDOW}
  OMU_GLS_PLANT="${OMU_GLS_PLANT}")
target_link_libraries(test_pe_gls PRIVATE omu_tb omu_model omu_ref
  ${CMAKE_CURRENT_BINARY_DIR}/Vomu_pe_gls_vl/Vomu_pe_gls__ALL.a
  ${CMAKE_CURRENT_BINARY_DIR}/Vomu_pe_gls_planted_vl/Vomu_pe_gls_planted__ALL.a
  ${CMAKE_CURRENT_BINARY_DIR}/Vomu_pe_gls_vl/libverilated.a
  z Threads::Threads)
gtest_discover_tests(test_pe_gls
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  PROPERTIES TIMEOUT 300 ENVIRONMENT "OMU_DATA=${OMU_DATA_DIR}" LABELS gls
  DISCOVERY_TIMEOUT 60)

# ---------------------------------------------------------------------------------------------
# omu_top: only on request (make gls-top, or cmake --build build --target test_top_gls)
# ---------------------------------------------------------------------------------------------
omu_gls_model(Vomu_top_gls TOP omu_top_gls NETLIST ${_gls_net}/top/omu_top_gl.v
  NETLIST_TARGET omu_top_gl_netlist RUNTIME OWN_JOBS)
add_executable(test_top_gls EXCLUDE_FROM_ALL test_top_gls.cpp gls_sram.cpp)
add_dependencies(test_top_gls Vomu_top_gls_model)
target_include_directories(test_top_gls PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/Vomu_top_gls_vl)
target_link_libraries(test_top_gls PRIVATE omu_tb omu_check omu_driver omu_model omu_ref
  ${CMAKE_CURRENT_BINARY_DIR}/Vomu_top_gls_vl/Vomu_top_gls__ALL.a
  ${CMAKE_CURRENT_BINARY_DIR}/Vomu_top_gls_vl/libverilated.a
  z Threads::Threads)
