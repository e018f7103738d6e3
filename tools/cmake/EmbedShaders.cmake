# SPDX-License-Identifier: MIT
# Build-time shader pipeline (STYLE.md section 6):
#   1. resolve `#include "file"` lines against shaders_es/,
#   2. validate every stage with glslangValidator (a broken shader fails the build with the
#      compiler's message),
#   3. write build/generated/loamap/shaders/<name>.h with constexpr std::string_view sources.
# The generated header holds no timestamps, so identical sources give identical headers.

set(LOAMAP_SHADER_GEN_DIR "${CMAKE_BINARY_DIR}/generated")
set(LOAMAP_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/EmbedShaderRun.cmake")

# loamap_shader_program(NAME <name> VERT <file> FRAG <file>)
# Paths are relative to shaders_es/. Every chunk is a dependency of every program: chunks
# are few and small, and this keeps the include graph out of CMake.
function(loamap_shader_program)
    cmake_parse_arguments(P "" "NAME;VERT;FRAG" "" ${ARGN})
    set(src "${CMAKE_CURRENT_SOURCE_DIR}")
    file(GLOB chunks CONFIGURE_DEPENDS "${src}/chunks/*.glsl" "${src}/*.h")
    set(out "${LOAMAP_SHADER_GEN_DIR}/loamap/shaders/${P_NAME}.h")
    add_custom_command(
        OUTPUT "${out}"
        COMMAND "${CMAKE_COMMAND}" -DNAME=${P_NAME} -DVERT=${P_VERT} -DFRAG=${P_FRAG}
                -DSRC_DIR=${src} -DOUT_DIR=${LOAMAP_SHADER_GEN_DIR}
                -DGLSLANG=${GLSLANG_VALIDATOR} -P "${LOAMAP_EMBED_SCRIPT}"
        DEPENDS "${src}/${P_VERT}" "${src}/${P_FRAG}" ${chunks} "${LOAMAP_EMBED_SCRIPT}"
        COMMENT "Validating and embedding shader program ${P_NAME}"
        VERBATIM)
    set_property(GLOBAL APPEND PROPERTY LOAMAP_SHADER_HEADERS "${out}")
    set_property(GLOBAL APPEND PROPERTY LOAMAP_SHADER_NAMES "${P_NAME}")
endfunction()
