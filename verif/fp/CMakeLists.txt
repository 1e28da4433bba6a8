# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# The float32 units (rtl/fp/) and the key conversion of the ray caster.

# test_ray_unit_<unit>: each float / fixed-point unit of the ray caster as its own top, against
# the model's soft-float and the host FPU (one executable per unit, test_fp_units.cpp).
# Entries are unit:id:suite (the id selects the unit in the source, the suite names its test).
foreach(_entry fadd:1:RayUnitFadd fmul:2:RayUnitFmul fdiv:3:RayUnitFdiv fsqrt:4:RayUnitFsqrt
               f2fix:5:RayUnitF2fix fle_sq:6:RayUnitFleSq)
  string(REPLACE ":" ";" _f ${_entry})
  list(GET _f 0 _u)
  list(GET _f 1 _id)
  list(GET _f 2 _suite)
  omu_add_tb(test_ray_unit_${_u} TOP omu_ray_${_u}
    SOURCES test_fp_units.cpp
    LIBS omu_model)
  target_include_directories(test_ray_unit_${_u} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/verif/ray)
  target_compile_definitions(test_ray_unit_${_u} PRIVATE OMU_RAY_UNIT=${_id} OMU_RAY_UNIT_SUITE=${_suite})
endforeach()
