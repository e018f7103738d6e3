# SPDX-License-Identifier: MIT
add_library(loamap_platform
    src/egl/EglContext.cpp
)
add_library(loamap::platform ALIAS loamap_platform)
target_include_directories(loamap_platform PUBLIC include)
target_link_libraries(loamap_platform PUBLIC loamap_format PRIVATE PkgConfig::EGL PkgConfig::GLESV2)
loamap_apply_policy(loamap_platform)

# A window for kiosks (SDL2, GLES 3 on EGL): its own target, so headless users need no SDL.
add_library(loamap_platform_sdl src/sdl/SdlWindow.cpp)
target_include_directories(loamap_platform_sdl PUBLIC include)
target_link_libraries(loamap_platform_sdl PUBLIC loamap_format PRIVATE PkgConfig::SDL2)
loamap_apply_policy(loamap_platform_sdl)
