# SPDX-License-Identifier: MIT
# cmake -DA=<dump dir> -DB=<dump dir> -P CompareShots.cmake
# The same script run through the window's SDL events (A) and headless (B) must leave every
# shot in the same view state: the event translation adds nothing and loses nothing. Numbers
# agree to 0.1 (SDL carries gesture positions as floats).

# tenths(<out> <decimal text>): the value in tenths, rounded (CMake's math is integer only).
function(tenths out text)
    if(text MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?$")
        set(sign "${CMAKE_MATCH_1}")
        set(int "${CMAKE_MATCH_2}")
        set(frac "${CMAKE_MATCH_4}00")
        string(SUBSTRING "${frac}" 0 2 two)
        string(SUBSTRING "${two}" 0 1 first)
        string(SUBSTRING "${two}" 1 1 second)
        math(EXPR v "${int} * 10 + ${first}")
        if(second GREATER_EQUAL 5)
            math(EXPR v "${v} + 1")
        endif()
        set(${out} "${sign}${v}" PARENT_SCOPE)
    else()
        set(${out} "${text}" PARENT_SCOPE) # not a number: compared as text
    endif()
endfunction()

file(GLOB shots RELATIVE ${B} ${B}/*.json)
list(FILTER shots EXCLUDE REGEX "stats.json")
if(NOT shots)
    message(FATAL_ERROR "no shots in ${B}")
endif()
foreach(shot IN LISTS shots)
    if(NOT EXISTS ${A}/${shot})
        message(FATAL_ERROR "${shot}: missing from ${A}")
    endif()
    file(READ ${A}/${shot} a)
    file(READ ${B}/${shot} b)
    foreach(key view distance_m pitch_deg heading_deg landmarks_enabled terrain "look_at_m;0"
            "look_at_m;1")
        string(JSON va GET "${a}" ${key})
        string(JSON vb GET "${b}" ${key})
        tenths(ta "${va}")
        tenths(tb "${vb}")
        if(NOT ta STREQUAL tb)
            message(FATAL_ERROR "${shot}: ${key} is ${va} in the window, ${vb} headless")
        endif()
    endforeach()
    message("${shot}: same view state")
endforeach()
