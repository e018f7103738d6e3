# SPDX-License-Identifier: MIT
add_library(loamap_platform
    src/egl/EglContext.cpp
)
add_library(loamap::platform ALIAS loamap_platform)
target_include_directories(loamap_platform PUBLIC include)
target_link_libraries(loamap_platform PUBLIC loamap_format PRIVATE PkgConfig::EGL PkgConfig::GLESV2)
loamap_apply_policy(loamap_platform)
