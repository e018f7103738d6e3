# SPDX-License-Identifier: MIT
# Included by the -P scripts that run a command expected to fail. expect_failure(RC OUTPUT REGEX)
# stops the script unless the exit status RC is non-zero and OUTPUT (stdout + stderr) matches
# REGEX: a bad input must give both a clear message and a failing exit code.
function(expect_failure rc output regex)
    if(rc EQUAL 0)
        message(FATAL_ERROR "expected a non-zero exit, got 0")
    endif()
    if(NOT "${output}" MATCHES "${regex}")
        message(FATAL_ERROR "output does not match '${regex}'")
    endif()
endfunction()
