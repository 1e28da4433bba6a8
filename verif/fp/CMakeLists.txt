# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# The float32 units (rtl/fp/) and the key conversion of the ray caster.

# test_fp_<unit> and test_ray_f2fix: each float unit and the fixed-point key conversion as its
# own top, against the model's soft-float and the host FPU (one executable per unit,
# test_fp_units.cpp). Entries are top:id:suite (the id selects the unit in the source, the
# suite names its test); the executable is the top's name with omu_ replaced by test_.
foreach(_entry omu_fp_add:1:RayUnitFadd omu_fp_mul:2:RayUnitFmul omu_fp_div:3:RayUnitFdiv
               omu_fp_sqrt:4:RayUnitFsqrt omu_ray_f2fix:5:RayUnitF2fix omu_fp_le_sq:6:RayUnitFleSq)
  string(REPLACE ":" ";" _f ${_entry})
  list(GET _f 0 _top)
  list(GET _f 1 _id)
  list(GET _f 2 _suite)
  string(REGEX REPLACE "^omu_" "test_" _tb ${_top})
  omu_add_tb(${_tb} TOP ${_top}
    SOURCES test_fp_units.cpp
    LIBS omu_model)
  target_include_directories(${_tb} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/verif/ray)
  target_compile_definitions(${_tb} PRIVATE OMU_RAY_UNIT=${_id} OMU_RAY_UNIT_SUITE=${_suite})
endforeach()
