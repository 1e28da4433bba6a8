# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# The training run of omu-sim-fast's profile-guided optimisation (harness/CMakeLists.txt,
# docs/simulator-speed.md): runs the instrumented omu-sim-fast-train on the first POINTS lines
# of the embedded scan.dat, so that its profile in PROFILE_DIR is the one omu-sim-fast is
# optimised with. cmake -DTRAIN=<exe> -DINPUT=<scan.dat.bz2> -DPOINTS=<n> -DPROFILE_DIR=<dir>
#   -DWORK=<dir> -DSTAMP=<file> -P pgo_train.cmake
foreach(_v TRAIN INPUT POINTS PROFILE_DIR WORK STAMP)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "pgo_train.cmake: -D${_v}=... missing")
  endif()
endforeach()

# A profile of an older model would not match this one: start empty.
file(REMOVE_RECURSE ${PROFILE_DIR})
file(MAKE_DIRECTORY ${PROFILE_DIR} ${WORK})

# The first POINTS lines of scan.dat (its NODE line and the start of its one scan).
find_program(BZCAT bzcat REQUIRED)
find_program(HEAD head REQUIRED)
execute_process(COMMAND ${BZCAT} ${INPUT} COMMAND ${HEAD} -n ${POINTS}
                OUTPUT_FILE ${WORK}/train.dat RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "pgo_train.cmake: could not read ${INPUT} (${_rc})")
endif()

execute_process(COMMAND ${TRAIN} ${WORK}/train.dat -q --check none --json ${WORK}/train.json
                OUTPUT_FILE ${WORK}/train.log ERROR_FILE ${WORK}/train.log RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "pgo_train.cmake: the training run failed (${_rc}); see ${WORK}/train.log")
endif()

file(GLOB _profiles ${PROFILE_DIR}/*.gcda)
list(LENGTH _profiles _n)
if(_n EQUAL 0)
  message(FATAL_ERROR "pgo_train.cmake: the training run wrote no profile into ${PROFILE_DIR}")
endif()
file(WRITE ${STAMP} "${_n} profile files\n")
message(STATUS "omu-sim-fast: training run done, ${_n} profile files in ${PROFILE_DIR}")
