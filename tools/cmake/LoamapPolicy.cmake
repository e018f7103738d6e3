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
string(TOLOWER "${LOAMAP_SANITIZE}" loamap_sanitize)
if(loamap_sanitize STREQUAL "on" OR loamap_sanitize STREQUAL "address")
    set(LOAMAP_SANITIZE_ADDRESS ON)
    target_compile_options(loamap_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
    target_link_options(loamap_options INTERFACE -fsanitize=address,undefined)
elseif(loamap_sanitize STREQUAL "thread")
    set(LOAMAP_SANITIZE_THREAD ON)
    target_compile_options(loamap_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(loamap_options INTERFACE -fsanitize=thread)
elseif(NOT loamap_sanitize STREQUAL "off" AND NOT loamap_sanitize STREQUAL "")
    message(FATAL_ERROR "LOAMAP_SANITIZE must be OFF, address or thread (got ${LOAMAP_SANITIZE})")
endif()

# loamap_apply_policy(target): C++20 without extensions, warnings, -Werror when LOAMAP_WERROR.
function(loamap_apply_policy target)
    set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF CXX_STANDARD 20
                                               CXX_STANDARD_REQUIRED ON)
    target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:loamap_options>)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wshadow=local)
    endif()
    if(LOAMAP_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()
