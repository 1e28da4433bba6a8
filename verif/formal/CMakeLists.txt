# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
#
# Formal proofs (docs/formal.md): yosys-smtbmc with z3, one ctest test per block, each
# running its proofs and its planted-bug negative tests through run.sh. Skipped (exit 77)
# when yosys-smtbmc or z3 is missing, a failure under CI=true.
foreach(_block fifo stack axil)
  add_test(NAME formal_${_block}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh -k -o ${CMAKE_BINARY_DIR}/formal/${_block}
            ${_block})
  set_tests_properties(formal_${_block} PROPERTIES
    TIMEOUT 900 SKIP_RETURN_CODE 77 LABELS formal)
endforeach()
