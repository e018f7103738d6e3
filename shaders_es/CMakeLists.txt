# SPDX-License-Identifier: MIT
include(programs.cmake)
get_property(headers GLOBAL PROPERTY LOAMAP_SHADER_HEADERS)
add_custom_target(loamap_shaders_gen DEPENDS ${headers})
add_library(loamap_shaders INTERFACE)
add_dependencies(loamap_shaders loamap_shaders_gen)
target_include_directories(loamap_shaders INTERFACE "${LOAMAP_SHADER_GEN_DIR}"
                                                    "${CMAKE_CURRENT_SOURCE_DIR}")
add_library(loamap::shaders ALIAS loamap_shaders)

# all.h: every program of the manifest, so tests compile each one on the driver without a
# hand-kept list.
get_property(names GLOBAL PROPERTY LOAMAP_SHADER_NAMES)
set(all "// Generated from shaders_es/programs.cmake. Do not edit.\n#pragma once\n#include <string_view>\n")
foreach(n IN LISTS names)
    string(APPEND all "#include <loamap/shaders/${n}.h>\n")
endforeach()
string(APPEND all "namespace loamap::shaders {\nstruct ProgramSource { std::string_view name, vertex, fragment; };\ninline constexpr ProgramSource kAllPrograms[] = {\n")
foreach(n IN LISTS names)
    string(APPEND all "    {${n}::kName, ${n}::kVertex, ${n}::kFragment},\n")
endforeach()
string(APPEND all "};\n}\n")
file(CONFIGURE OUTPUT "${LOAMAP_SHADER_GEN_DIR}/loamap/shaders/all.h" CONTENT "${all}")
