# SPDX-License-Identifier: MIT
# Shared helpers for the tools and tests: PNG IO, argument parsing, the headless path. Tools see
# runtime/include and loamap_testing's headers only (docs/architecture.md, "Doors").

add_library(loamap_tools_common STATIC
    common/Headless.cpp
    common/ViewArgs.cpp
    common/RouteArgs.cpp
    common/Png.cpp
    common/StyleDoc.cpp
    common/HttpSource.cpp
)
target_include_directories(loamap_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(CURL REQUIRED) # packs over HTTP (common/HttpSource): the tools only, never the runtime
target_link_libraries(loamap_tools_common PUBLIC loamap_format loamap_testing loamap_platform PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json CURL::libcurl)
loamap_apply_policy(loamap_tools_common)

add_executable(loamap-render loamap-render/main.cpp)
target_link_libraries(loamap-render PRIVATE loamap_tools_common)
loamap_apply_policy(loamap-render)

add_executable(loamap-inspect loamap-inspect/main.cpp loamap-inspect/PlainGlb.cpp)
target_link_libraries(loamap-inspect PRIVATE loamap_format loamap_testing nlohmann_json::nlohmann_json)
loamap_apply_policy(loamap-inspect)

# The kiosk viewer: SDL2 window or headless scripts, over the runtime's controller.
add_library(loamap_view_core STATIC loamap-view/Script.cpp loamap-view/ScriptRunner.cpp loamap-view/Viewer.cpp loamap-view/Hud.cpp
    loamap-view/Trace.cpp)
target_include_directories(loamap_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/loamap-view)
target_link_libraries(loamap_view_core PUBLIC loamap_runtime loamap_tools_common PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB)
loamap_apply_policy(loamap_view_core)

add_executable(loamap-view loamap-view/main.cpp loamap-view/Window.cpp)
target_link_libraries(loamap-view PRIVATE loamap_view_core loamap_tools_common loamap_platform_sdl PkgConfig::SDL2)
loamap_apply_policy(loamap-view)
