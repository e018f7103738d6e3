# SPDX-License-Identifier: MIT
# One place for language level, warnings and sanitizers (MapLibre/cesium-native pattern).
add_library(loamap_options INTERFACE)
target_compile_features(loamap_options INTERFACE cxx_std_20)
target_compile_definitions(loamap_options INTERFACE GLM_FORCE_EXPLICIT_CTOR)
if(LOAMAP_FUZZ)
    # Coverage for libFuzzer in every library the fuzz target links (clang only).
    target_compile_options(loamap_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
    target_link_options(loamap_options INTERFACE -fsanitize=address,undefined)
endif()
if(LOAMAP_SANITIZE)
    target_compile_options(loamap_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
    target_link_options(loamap_options INTERFACE -fsanitize=address,undefined)
endif()

# loamap_apply_policy(target): C++20 without extensions, warnings, -Werror when LOAMAP_WERROR.
function(loamap_apply_policy target)
    set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF CXX_STANDARD 20
                                               CXX_STANDARD_REQUIRED ON)
    target_link_libraries(${target} PRIVATE loamap_options)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wshadow=local)
    endif()
    if(LOAMAP_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()
