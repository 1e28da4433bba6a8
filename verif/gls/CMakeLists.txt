# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# Gate-level simulation of omu_pe (docs/verification.md "Gate-level simulation"):
#   1. scripts/gls_netlist.sh: make synth's generic flow of omu_pe, flattened, renamed
#      omu_pe_gl, as Verilog; also the same netlist with one gate complemented (OMU_GLS_PLANT).
#      Re-run whenever an RTL file, the file list or one of the scripts changes.
#   2. Verilator, at build time (the netlist does not exist when CMake configures, so this is
#      not omu_verilate): the wrapper omu_pe_gls (RTL PE + netlist + comparison) with the SRAM
#      model omu_sram_1rw_macro.sv on both sides (OMU_SRAM_BLACKBOX), the same options as
#      omu_verilate (assertions, -Wall, random initial state, FST), built into a static
#      library by Verilator's own make (--build), compiled through ccache when there is one.
#   3. test_pe_gls: the GoogleTest binary with both models (the netlist and the planted one).

set(OMU_GLS_PLANT "path_word_val[16]" CACHE STRING
    "The net whose driving gate the planted netlist complements (scripts/gls_netlist.sh --plant)")
set(OMU_GLS_WINDOW 40000 CACHE STRING
    "Updates of the real-scan window of PeGls.RealScanStreamMatchesRtlAndModel (CI budget; env OMU_GLS_WINDOW overrides)")

find_program(OMU_VERILATOR verilator REQUIRED)
find_program(OMU_YOSYS yosys REQUIRED)

set(_gls_net ${CMAKE_CURRENT_BINARY_DIR}/netlist)
set(_gls_scripts ${CMAKE_SOURCE_DIR}/scripts/gls_netlist.sh ${CMAKE_SOURCE_DIR}/scripts/synth.sh
    ${CMAKE_SOURCE_DIR}/scripts/synth_report.py)
add_custom_command(
  OUTPUT ${_gls_net}/omu_pe_gl.v ${_gls_net}/planted/omu_pe_gl.v
  COMMAND ${CMAKE_COMMAND} -E env YOSYS=${OMU_YOSYS} SYNTH_JOBS=1
          ${CMAKE_SOURCE_DIR}/scripts/gls_netlist.sh ${_gls_net} omu_pe --plant ${OMU_GLS_PLANT}
  DEPENDS ${OMU_RTL_SOURCES} ${CMAKE_SOURCE_DIR}/rtl/omu.f ${_gls_scripts}
  COMMENT "Yosys: generic netlist of omu_pe for the gate-level simulation (scripts/gls_netlist.sh)"
  VERBATIM)
# One target runs Yosys; the models depend on it (two targets may not both run the command).
add_custom_target(omu_pe_gl_netlist DEPENDS ${_gls_net}/omu_pe_gl.v ${_gls_net}/planted/omu_pe_gl.v)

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

# omu_gls_model(<prefix> <netlist> [RUNTIME]): verilates omu_pe_gls over <netlist> into
# <prefix>_vl/<prefix>__ALL.a, with RUNTIME also the Verilator run-time library
# <prefix>_vl/libverilated.a (make -f verilated_lib.mk; one per executable); target
# <prefix>_model builds them.
function(omu_gls_model prefix netlist)
  set(_vdir ${CMAKE_CURRENT_BINARY_DIR}/${prefix}_vl)
  set(_rt_out "")
  set(_rt_cmd "")
  if("RUNTIME" IN_LIST ARGN)
    set(_rt_out ${_vdir}/libverilated.a)
    set(_rt_cmd COMMAND ${CMAKE_COMMAND} -E env CCACHE_NOHASHDIR=1 CCACHE_BASEDIR=${CMAKE_BINARY_DIR}
        make -C ${_vdir} -f ${prefix}.mk -f ${CMAKE_CURRENT_SOURCE_DIR}/verilated_lib.mk
        ${_gls_objcache} libverilated.a)
  endif()
  set(_src ${CMAKE_SOURCE_DIR}/lint/omu.vlt ${CMAKE_CURRENT_SOURCE_DIR}/omu_pe_gls.vlt ${_gls_rtl}
      ${CMAKE_CURRENT_SOURCE_DIR}/omu_sram_1rw_macro.sv ${netlist}
      ${CMAKE_CURRENT_SOURCE_DIR}/omu_pe_gls.sv)
  add_custom_command(
    OUTPUT ${_vdir}/${prefix}__ALL.a ${_vdir}/${prefix}.h ${_rt_out}
    COMMAND ${CMAKE_COMMAND} -E env CCACHE_NOHASHDIR=1 CCACHE_BASEDIR=${CMAKE_BINARY_DIR}
            CCACHE_SLOPPINESS=time_macros,include_file_mtime,include_file_ctime
            ${OMU_VERILATOR} --cc --build -j 2 --prefix ${prefix} --Mdir ${_vdir}
            --top-module omu_pe_gls -GRows=4096
            --assert -Wall --x-assign unique --x-initial unique --trace-fst --trace-structs
            -DOMU_SRAM_BLACKBOX ${_gls_incs} ${_gls_makeflags} ${_src}
    ${_rt_cmd}
    COMMAND ${CMAKE_COMMAND} -E touch ${_vdir}/${prefix}__ALL.a
    DEPENDS ${_src} ${CMAKE_CURRENT_SOURCE_DIR}/verilated_lib.mk
    COMMENT "Verilator: omu_pe_gls over ${netlist}"
    VERBATIM)
  add_custom_target(${prefix}_model DEPENDS ${_vdir}/${prefix}__ALL.a)
  add_dependencies(${prefix}_model omu_pe_gl_netlist)
endfunction()

omu_gls_model(Vomu_pe_gls ${_gls_net}/omu_pe_gl.v RUNTIME)
omu_gls_model(Vomu_pe_gls_planted ${_gls_net}/planted/omu_pe_gl.v)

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
