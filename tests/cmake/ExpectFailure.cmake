# SPDX-License-Identifier: MIT
# cmake -DCMD="prog|arg|..." -DREGEX="..." -P ExpectFailure.cmake
# Passes when CMD (arguments separated by '|') exits non-zero and its output (stdout + stderr)
# matches REGEX: a bad input must give both a clear message and a failing exit code.
string(REPLACE "|" ";" cmd "${CMD}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(rc EQUAL 0)
    message(FATAL_ERROR "expected a non-zero exit, got 0")
endif()
if(NOT "${out}${err}" MATCHES "${REGEX}")
    message(FATAL_ERROR "output does not match '${REGEX}'")
endif()
