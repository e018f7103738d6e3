# SPDX-License-Identifier: MIT
# Shared helpers for the tools and tests: PNG IO, argument parsing, the headless path.
add_library(loamap_tools_common STATIC
    common/Args.cpp
    common/Headless.cpp
    common/Png.cpp
)
target_include_directories(loamap_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(loamap_tools_common PUBLIC loamap_runtime loamap_platform PRIVATE PkgConfig::STB)
loamap_apply_policy(loamap_tools_common)

add_executable(loamap-render loamap-render/main.cpp)
target_link_libraries(loamap-render PRIVATE loamap_tools_common)
loamap_apply_policy(loamap-render)
