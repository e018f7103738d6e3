# SPDX-License-Identifier: MIT
# Builds the embedding example against an installed loamap (cmake --install ... --prefix P;
# cmake -S examples/embed -B b -DCMAKE_PREFIX_PATH=P). Not part of the main build.
cmake_minimum_required(VERSION 3.25)
project(loamap_embed LANGUAGES C)
find_package(loamap 0.1 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(loamap-embed main.c)
target_link_libraries(loamap-embed PRIVATE loamap::runtime PkgConfig::SDL2 PkgConfig::GLESV2 PkgConfig::STB)
target_include_directories(loamap-embed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_compile_options(loamap-embed PRIVATE -Wall -Wextra -Werror)
