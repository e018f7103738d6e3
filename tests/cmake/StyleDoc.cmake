# SPDX-License-Identifier: MIT
# cmake -DRENDER=loamap-render -DDOC=docs/style.md -P StyleDoc.cmake
# Passes when docs/style.md is what the options' key table makes of it (loamap-render
# --style-doc).
execute_process(COMMAND ${RENDER} --style-doc RESULT_VARIABLE rc OUTPUT_VARIABLE page)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${RENDER} --style-doc exited with ${rc}")
endif()
file(READ ${DOC} doc)
if(NOT page STREQUAL doc)
    message(FATAL_ERROR "${DOC} differs from `loamap-render --style-doc`: run tools/gen-cli-doc.sh")
endif()
string(REGEX MATCHALL "\n\\| `[a-z_.]+` \\|" keys "${doc}")
list(LENGTH keys n)
message("${n} keys in ${DOC}")
