# SPDX-License-Identifier: MIT
# cmake -DCMD="prog|arg|..." -DREGEX="..." -P ExpectFailure.cmake
# Passes when CMD (arguments separated by '|') exits non-zero and its output (stdout + stderr)
# matches REGEX: a bad input must give both a clear message and a failing exit code.
include(${CMAKE_CURRENT_LIST_DIR}/ExpectFailureCheck.cmake)
string(REPLACE "|" ";" cmd "${CMD}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
expect_failure("${rc}" "${out}${err}" "${REGEX}")
