# SPDX-License-Identifier: MIT
# loamap-pack --quiet prints nothing on a clean input, and still writes the pack and the report;
# without it the summary names the output.
#   cmake -DPACK=... -DINPUT=... -DOUT=dir -P QuietPack.cmake
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${PACK} ${INPUT} -o ${OUT}/quiet.loapack --report ${OUT}/quiet.json --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "loamap-pack --quiet failed (${rc}): ${err}")
endif()
if(NOT "${out}${err}" STREQUAL "")
    message(FATAL_ERROR "loamap-pack --quiet printed:\n${out}${err}")
endif()
foreach(f quiet.loapack quiet.json)
    if(NOT EXISTS ${OUT}/${f})
        message(FATAL_ERROR "loamap-pack --quiet did not write ${f}")
    endif()
endforeach()
execute_process(COMMAND ${PACK} ${INPUT} -o ${OUT}/loud.loapack RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "-> ${OUT}/loud.loapack")
    message(FATAL_ERROR "loamap-pack without --quiet printed no summary naming its output:\n${err}")
endif()
