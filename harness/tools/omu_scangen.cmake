# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# The benchmark tools (docs/performance.md), included from harness/CMakeLists.txt:
#   omu_scangen        the virtual range sensor library (harness/src/scangen/scangen.cpp), unit-tested in
#                      verif/host;
#   omu-scangen        writes .graph workloads from the published OctoMap maps;
#   omu-octomap-bench  the CPU baseline: OctoMap on the same .graph, ray form and insertPointCloud.
if(DEFINED OMU_DATA_DIR)
  set(_omu_scangen_data ${OMU_DATA_DIR})
else()
  get_filename_component(_omu_scangen_data ${CMAKE_SOURCE_DIR}/../shared/data ABSOLUTE)
endif()

add_library(omu_scangen STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/scangen/scangen.cpp)
target_include_directories(omu_scangen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(omu_scangen PUBLIC ${OCTOMAP_LIBRARIES} fmt::fmt)

add_executable(omu-scangen ${CMAKE_CURRENT_SOURCE_DIR}/tools/omu_scangen.cpp)
target_link_libraries(omu-scangen PRIVATE omu_scangen ${OCTOMAP_LIBRARIES} fmt::fmt)
target_compile_definitions(omu-scangen PRIVATE OMU_SCANGEN_DATA_DIR="${_omu_scangen_data}")
set_target_properties(omu-scangen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(omu-octomap-bench ${CMAKE_CURRENT_SOURCE_DIR}/tools/omu_octomap_bench.cpp)
target_include_directories(omu-octomap-bench PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(omu-octomap-bench PRIVATE omu_scangen ${OCTOMAP_LIBRARIES} fmt::fmt)
target_compile_definitions(omu-octomap-bench PRIVATE OCTOMAP_VERSION="${octomap_VERSION}")
set_target_properties(omu-octomap-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
