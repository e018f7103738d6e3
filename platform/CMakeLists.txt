# SPDX-License-Identifier: MIT
if(EMSCRIPTEN)
    # The browser: a WebGL 2 context on a canvas and the C API, as loamap.js + loamap.wasm
    # (docs/web.md). The exported functions are the C API's, read from its headers.
    set(exports _malloc _free)
    foreach(h loamap.h loamap_content.h loamap_options.h)
        file(STRINGS "${PROJECT_SOURCE_DIR}/runtime/include/loamap/${h}" lines
             REGEX "^[a-z_ ]+[ *]loamap_[a-z0-9_]+\\(")
        foreach(line IN LISTS lines)
            string(REGEX MATCH "loamap_[a-z0-9_]+\\(" name "${line}")
            string(REPLACE "(" "" name "${name}")
            list(APPEND exports "_${name}")
        endforeach()
    endforeach()
    list(APPEND exports _loamap_web_context _loamap_web_release _loamap_web_pack_open_stream)
    list(REMOVE_DUPLICATES exports)
    list(JOIN exports "," exports)
    add_executable(loamap_web src/web/WebContext.cpp)
    set_target_properties(loamap_web PROPERTIES OUTPUT_NAME loamap SUFFIX ".js")
    target_link_libraries(loamap_web PRIVATE loamap_runtime)
    target_link_options(loamap_web PRIVATE
        -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
        -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createLoamap -sENVIRONMENT=web
        "-sEXPORTED_FUNCTIONS=[${exports}]"
        "-sEXPORTED_RUNTIME_METHODS=[ccall,cwrap,FS,UTF8ToString,stringToUTF8,getValue,setValue]")
    loamap_apply_policy(loamap_web)
    return()
endif()

add_library(loamap_platform
    src/egl/EglContext.cpp
    src/heap/SoftwareHeap.cpp
)
add_library(loamap::platform ALIAS loamap_platform)
target_include_directories(loamap_platform PUBLIC include)
target_link_libraries(loamap_platform PUBLIC loamap_format PRIVATE PkgConfig::EGL PkgConfig::GLESV2)
loamap_apply_policy(loamap_platform)

# A window for kiosks (SDL2, GLES 3 on EGL): its own target, so headless users need no SDL.
add_library(loamap_platform_sdl src/sdl/SdlWindow.cpp)
target_include_directories(loamap_platform_sdl PUBLIC include)
target_link_libraries(loamap_platform_sdl PUBLIC loamap_format PRIVATE loamap_platform PkgConfig::SDL2)
loamap_apply_policy(loamap_platform_sdl)
