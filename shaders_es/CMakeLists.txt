# SPDX-License-Identifier: MIT
include(programs.cmake)
get_property(headers GLOBAL PROPERTY LOAMAP_SHADER_HEADERS)
add_custom_target(loamap_shaders_gen DEPENDS ${headers})
add_library(loamap_shaders INTERFACE)
add_dependencies(loamap_shaders loamap_shaders_gen)
target_include_directories(loamap_shaders INTERFACE "${LOAMAP_SHADER_GEN_DIR}"
                                                    "${CMAKE_CURRENT_SOURCE_DIR}")
add_library(loamap::shaders ALIAS loamap_shaders)
