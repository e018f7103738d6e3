# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(loamap VERSION 0.1.0 LANGUAGES C CXX)

set(LOAMAP_SANITIZE OFF CACHE STRING
    "Sanitizers: OFF, address (ASan + UBSan; ON means the same) or thread (TSan)")
option(LOAMAP_WERROR "Treat warnings in loamap's own code as errors (CI turns this on)" OFF)
option(LOAMAP_BUILD_TESTS "Build the tests" ON)
option(LOAMAP_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/tools/cmake")
include(LoamapPolicy)

# All dependencies are found here, once (cesium-native style).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(draco REQUIRED)
find_package(meshoptimizer REQUIRED) # EXT_meshopt_compression: the second tile codec
find_package(nlohmann_json REQUIRED)
find_package(tl-expected REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLESV2 REQUIRED IMPORTED_TARGET glesv2)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2) # loamap-view and the embedding example
find_package(Boost 1.74 REQUIRED) # Boost.Graph (header-only): routes in the runtime
find_package(CGAL REQUIRED)
find_package(GDAL REQUIRED)
find_package(ZLIB REQUIRED)
find_package(LibLZMA REQUIRED) # the pack's compressed streams (runtime)
find_package(BZip2 REQUIRED)
find_package(EXPAT REQUIRED)
find_path(OSMIUM_INCLUDE_DIR osmium/version.hpp REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
if(LOAMAP_BUILD_TESTS)
    find_package(GTest REQUIRED)
    find_package(benchmark REQUIRED)
endif()

include(EmbedShaders)

add_subdirectory(shaders_es)
add_subdirectory(runtime)
add_subdirectory(platform)
add_subdirectory(tools)
add_subdirectory(preprocessor)
include(LoamapInstall)
if(LOAMAP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
