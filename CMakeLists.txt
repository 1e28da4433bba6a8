# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.16)
# C is enabled because PCL's VTK dependency needs it at configure time.
project(omu VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# ccache: every verilated model compiles the same Verilator runtime again; with the build
# directory not hashed and paths made relative, those compiles (and a rebuild in another
# clone) hit the cache.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(_omu_launcher env CCACHE_NOHASHDIR=1 CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_SLOPPINESS=time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${_omu_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_omu_launcher})
endif()

find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT})
find_package(octomap REQUIRED)
find_package(GTest REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Verilated models run single-threaded: --threads 2 is far slower on 2 cores.
set(VL_THREADS 1 CACHE STRING "Verilator model threads")

# OMU_COVERAGE (make coverage, scripts/coverage.sh, docs/coverage.md; its own build directory,
# build-cov): every verilated model gets --coverage (line, toggle, user), the coverage waivers
# (verif/cov/omu_cov.vlt) and the cover-point modules bound into the RTL blocks (verif/cov/);
# each Dut writes its counts to $OMU_COVERAGE_DIR (harness/include/omu/sim/dut.h).
option(OMU_COVERAGE "Verilate every model with coverage and the cover points of verif/cov" OFF)
set(OMU_COV_VLT "")
set(OMU_COV_SOURCES "")
set(OMU_COV_ARGS "")
if(OMU_COVERAGE)
  set(OMU_COV_VLT ${CMAKE_SOURCE_DIR}/verif/cov/omu_cov.vlt)
  set(OMU_COV_ARGS -I${CMAKE_SOURCE_DIR}/verif/cov)
  # The coverage models are several times the C++ of the normal ones (a counter per line,
  # branch and toggle bit): compile their slow path (construction) with -O0 and the rest with
  # -O1, both without debug info, which more than halves the build on the project's 2 cores.
  set(OMU_COV_OPT_SLOW -O0 -g0)
  set(OMU_COV_OPT_FAST -O1 -g0)
  file(GLOB OMU_COV_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verif/cov/*.sv)
  list(SORT OMU_COV_SOURCES)
endif()

# ---------------------------------------------------------------------------------------------
# The RTL file list (rtl/omu.f) is the one source of truth for lint, synthesis and simulation.
# ---------------------------------------------------------------------------------------------
set(OMU_RTL_SOURCES "")
set(OMU_RTL_INCDIRS "")
file(STRINGS ${CMAKE_SOURCE_DIR}/rtl/omu.f _omu_f)
foreach(_line IN LISTS _omu_f)
  string(STRIP "${_line}" _line)
  if(_line STREQUAL "" OR _line MATCHES "^//")
    continue()
  endif()
  if(_line MATCHES "^\\+incdir\\+(.*)$")
    list(APPEND OMU_RTL_INCDIRS ${CMAKE_SOURCE_DIR}/${CMAKE_MATCH_1})
  else()
    list(APPEND OMU_RTL_SOURCES ${CMAKE_SOURCE_DIR}/${_line})
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/rtl/omu.f)

# omu_verilate(<target> TOP <module> [PREFIX <Vname>] [PARAMS <Name>=<Value>...]
#              [ARGS <verilator args>...] [RTL <extra .sv files>...]
#              [FAST [PGO_GENERATE <profile dir> DIRECTORY <name>]])
# Verilates <module> from the file list into <target>, with assertions and FST tracing
# (--trace-structs: the fields of node words and keys are separate signals in GTKWave).
# FAST: the speed build instead (omu-sim-fast, docs/simulator-speed.md): no --assert, no trace
# support, --x-assign fast --x-initial fast, the model's fast-path code at -O3; never with
# coverage. Every testbench uses the checked build.
# PGO_GENERATE: the training half of a profile-guided build (harness/CMakeLists.txt,
# OMU_SIM_PGO): verilated into <name>_vl, every source of <target> compiled at -O2 and
# instrumented, the program writing its profile into <profile dir> when it runs;
# omu_pgo_use() builds the optimised program from the same sources.
# Each PARAMS entry is written once for both sides: -G<Name>=<Value> for Verilator, the
# definition OMU_PARAM_<NAME>=<Value> (name upper-cased) for the target's C++ sources, and the
# target property OMU_PARAM_<NAME> for other targets that need the value.
# RTL: .sv files outside rtl/omu.f, read after it (they may use its packages); ARGS come
# before the sources on Verilator's command line (configuration files, options).
function(omu_verilate target)
  cmake_parse_arguments(OV "FAST" "TOP;PREFIX;PGO_GENERATE;DIRECTORY" "PARAMS;ARGS;RTL" ${ARGN})
  if(NOT OV_PREFIX)
    set(OV_PREFIX V${OV_TOP})
  endif()
  set(_gargs "")
  foreach(_p IN LISTS OV_PARAMS)
    if(NOT _p MATCHES "^([A-Za-z][A-Za-z0-9_]*)=(.+)$")
      message(FATAL_ERROR "omu_verilate(${target}): PARAMS entry \"${_p}\" is not Name=Value")
    endif()
    set(_name ${CMAKE_MATCH_1})
    set(_value ${CMAKE_MATCH_2})
    string(TOUPPER ${_name} _upper)
    list(APPEND _gargs -G${_name}=${_value})
    target_compile_definitions(${target} PRIVATE OMU_PARAM_${_upper}=${_value})
    set_property(TARGET ${target} PROPERTY OMU_PARAM_${_upper} ${_value})
  endforeach()
  if(OV_FAST)
    set(_opt OPT_FAST -O3)
    set(_dir ${target})
    if(OV_PGO_GENERATE)
      set(_opt "")
      set(_dir ${OV_DIRECTORY})
      omu_pgo_flags(${target} -fprofile-generate=${OV_PGO_GENERATE} -fprofile-update=single)
      target_link_options(${target} PRIVATE -fprofile-generate=${OV_PGO_GENERATE})
    endif()
    verilate(${target}
      TOP_MODULE ${OV_TOP}
      PREFIX ${OV_PREFIX}
      SOURCES ${CMAKE_SOURCE_DIR}/lint/omu.vlt ${OMU_RTL_SOURCES} ${OV_RTL}
      INCLUDE_DIRS ${OMU_RTL_INCDIRS}
      THREADS ${VL_THREADS}
      ${_opt}
      DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${_dir}_vl
      VERILATOR_ARGS -Wall --x-assign fast --x-initial fast ${_gargs} ${OV_ARGS})
    return()
  endif()
  set(_cov "")
  if(OMU_COVERAGE)
    set(_cov COVERAGE OPT_SLOW ${OMU_COV_OPT_SLOW} OPT_FAST ${OMU_COV_OPT_FAST})
  endif()
  verilate(${target} ${_cov}
    TOP_MODULE ${OV_TOP}
    PREFIX ${OV_PREFIX}
    SOURCES ${CMAKE_SOURCE_DIR}/lint/omu.vlt ${OMU_COV_VLT} ${OMU_RTL_SOURCES} ${OV_RTL} ${OMU_COV_SOURCES}
    INCLUDE_DIRS ${OMU_RTL_INCDIRS}
    TRACE_FST
    THREADS ${VL_THREADS}
    DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${target}_vl
    VERILATOR_ARGS --assert -Wall --x-assign unique --x-initial unique --trace-structs ${_gargs} ${OMU_COV_ARGS} ${OV_ARGS})
endfunction()

# omu_pgo_flags(<target> <flags>...): the compile flags of one half of a profile-guided build.
# -O2: with a profile it ran 1.5-3 % faster than -O3 here (docs/simulator-speed.md). GCC names
# a profile file after its object file's path, which -fprofile-prefix-path makes relative to
# the target's object directory, and checks it against the source file's path: both halves
# compile the same files (the same path, the same definitions) into objects of the same
# relative path. Neither goes through ccache (it cannot see the profile an object was built
# with).
function(omu_pgo_flags target)
  target_compile_options(${target} PRIVATE -O2 ${ARGN}
                         -fprofile-prefix-path=${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${target}.dir)
  set_target_properties(${target} PROPERTIES CXX_COMPILER_LAUNCHER "" C_COMPILER_LAUNCHER "")
endfunction()

# omu_pgo_use(<target> FROM <training target> PROFILE <profile dir>): <target> compiles the
# sources of <training target> (omu_verilate ... PGO_GENERATE) with its include directories,
# definitions and libraries, optimised with the profile in <profile dir>; the caller orders
# the training run before it (add_dependencies). A source change recompiles both halves, in
# that order. -fprofile-partial-training: code the training run did not reach stays optimised
# for speed, not for size.
function(omu_pgo_use target)
  cmake_parse_arguments(PU "" "FROM;PROFILE" "" ${ARGN})
  foreach(_p SOURCES INCLUDE_DIRECTORIES COMPILE_DEFINITIONS LINK_LIBRARIES)
    get_target_property(_v ${PU_FROM} ${_p})
    if(_v)
      set_property(TARGET ${target} APPEND PROPERTY ${_p} ${_v})
    endif()
  endforeach()
  # -Wno-missing-profile: inline functions the instrumented build inlined everywhere have no
  # profile of their own (~120 warnings); pgo_train.cmake fails the build if no profile was written.
  # -fno-tracer: -fprofile-use turns on GCC's tail duplication (-ftracer), which on the PE's
  # verilated functions (thousands of branches each) took ~100 s per file instead of ~4 s
  # (9 files: ~9 minutes of the build on 2 cores; docs/simulator-speed.md).
  omu_pgo_flags(${target} -fprofile-use=${PU_PROFILE} -fprofile-partial-training -Wno-missing-profile
                -fno-tracer)
endfunction()

# ---------------------------------------------------------------------------------------------
# harness/: simulation support, C++ models, OctoMap reference helpers
# ---------------------------------------------------------------------------------------------
add_subdirectory(harness)

# ---------------------------------------------------------------------------------------------
# verif/: GoogleTest testbenches under ctest
# ---------------------------------------------------------------------------------------------
enable_testing()
include(GoogleTest)

# omu_add_tb(<name> TOP <module> SOURCES <cpp...> [PARAMS <Name>=<Value>...]
#            [ARGS <verilator args>] [RTL <extra .sv files>] [LIBS <libs>] [TIMEOUT <s>])
# One verilated model per test executable (each carries its own Verilator runtime); omu_tb
# (verif/common) gives main() and the shared testbench helpers. PARAMS: as omu_verilate (the
# testbench reads OMU_PARAM_<NAME>).
function(omu_add_tb name)
  cmake_parse_arguments(TB "" "TOP;TIMEOUT" "SOURCES;PARAMS;ARGS;RTL;LIBS" ${ARGN})
  add_executable(${name} ${TB_SOURCES})
  set_property(GLOBAL APPEND PROPERTY OMU_TB_TARGETS ${name})
  target_link_libraries(${name} PRIVATE omu_tb ${TB_LIBS})
  omu_verilate(${name} TOP ${TB_TOP} PREFIX V${TB_TOP} PARAMS ${TB_PARAMS} ARGS ${TB_ARGS} RTL ${TB_RTL})
  if(NOT TB_TIMEOUT)
    set(TB_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PROPERTIES TIMEOUT ${TB_TIMEOUT} ENVIRONMENT "OMU_DATA=${OMU_DATA_DIR}"
    DISCOVERY_TIMEOUT 60)
endfunction()

set(OMU_DATA_DIR ${CMAKE_SOURCE_DIR}/../shared/data CACHE PATH "Directory with the shared real datasets")

add_subdirectory(verif)

# make coverage builds only the testbenches (omu_coverage_tbs: every omu_add_tb target), not
# omu-sim, the tools and the host tests, which add no RTL coverage of their own.
if(OMU_COVERAGE)
  get_property(_omu_tbs GLOBAL PROPERTY OMU_TB_TARGETS)
  add_custom_target(omu_coverage_tbs DEPENDS ${_omu_tbs})
endif()

# Checks of files no testbench compiles (SRAM example, SDC, docs paths): label `checks`.
include(cmake/checks.cmake)
