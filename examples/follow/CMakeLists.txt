# SPDX-License-Identifier: MIT
# Builds the follow-the-trace example against an installed loamap (cmake --install ... --prefix
# P; cmake -S examples/follow -B b -DCMAKE_PREFIX_PATH=P). Not part of the main build.
cmake_minimum_required(VERSION 3.25)
project(loamap_follow LANGUAGES C)
find_package(loamap 0.1 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(loamap-follow main.c)
target_link_libraries(loamap-follow PRIVATE loamap::runtime PkgConfig::SDL2 PkgConfig::GLESV2 PkgConfig::STB m)
target_include_directories(loamap-follow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_compile_options(loamap-follow PRIVATE -Wall -Wextra -Werror)
