# SPDX-License-Identifier: MIT
# cmake -DBUILD=<loamap build> -DSOURCE=<repo> -DWORK=<scratch> -DPACK=<pack> -P InstallAndEmbed.cmake
# The install as an app sees it: `cmake --install` into a fresh prefix, the C
# example built against it with find_package and run headless (SDL's offscreen driver), a C++
# program linked against the static library, pkg-config's flags, and the shared library's
# exports limited to loamap_*.
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
    endif()
    set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f include/loamap/loamap.h include/loamap/loamap_options.h include/loamap/MapRenderer.h
          include/loamap/StyleJson.h lib/libloamap.a
          lib/cmake/loamap/loamapConfig.cmake lib/pkgconfig/loamap.pc)
    if(NOT EXISTS ${prefix}/${f})
        message(FATAL_ERROR "not installed: ${f}")
    endif()
endforeach()
# Internals of the tree are not installed, and no installed header names one.
foreach(f pack/EarClip.h pack/EdgeSplit.h pack/WoodCanopy.h pack/Prisms.h pack/Varint.h pack/Bytes.h pack/Compress.h
          pack/RoadRibbon.h pack/Streets.h
          pack/Glb.h Parallel.h Planar.h TileMesh.h Names.h FileIo.h Check.h Args.h)
    if(EXISTS ${prefix}/include/loamap/${f})
        message(FATAL_ERROR "installed, but not for apps: include/loamap/${f}")
    endif()
endforeach()
file(GLOB_RECURSE installed_headers ${prefix}/include/loamap/*.h)
foreach(h ${installed_headers})
    file(STRINGS ${h} includes REGEX "#include <loamap/")
    foreach(line ${includes})
        string(REGEX REPLACE ".*#include <(loamap/[^>]+)>.*" "\\1" inc "${line}")
        if(NOT EXISTS ${prefix}/include/${inc})
            message(FATAL_ERROR "${h} includes ${inc}, which is not installed")
        endif()
    endforeach()
endforeach()
file(GLOB sonames ${prefix}/lib/libloamap.so.*.*.*)
if(NOT sonames)
    message(FATAL_ERROR "no versioned libloamap.so.X.Y.Z")
endif()

# Only the C API is exported.
run(nm -D --defined-only ${prefix}/lib/libloamap.so)
string(REGEX MATCHALL "[0-9a-f]+ [TDBRW] [^\n]+" symbols "${out}")
list(LENGTH symbols count)
foreach(s IN LISTS symbols)
    if(NOT s MATCHES " loamap_[a-z_0-9]+@@LOAMAP_0$")
        message(FATAL_ERROR "libloamap.so exports a symbol outside the C API: ${s}")
    endif()
endforeach()
if(count LESS 40)
    message(FATAL_ERROR "libloamap.so exports only ${count} symbols")
endif()
foreach(fn loamap_set_options_json loamap_get_options_json loamap_set_style_json)
    if(NOT out MATCHES " ${fn}@@LOAMAP_0")
        message(FATAL_ERROR "libloamap.so does not export ${fn} (loamap_options.h)")
    endif()
endforeach()

# pkg-config.
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
run(pkg-config --cflags --libs loamap)
if(NOT out MATCHES "-I${prefix}/lib/pkgconfig/../../include" OR NOT out MATCHES "-lloamap")
    message(FATAL_ERROR "pkg-config flags: ${out}")
endif()

# The C example, against the installed package, run headless.
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/embed -B ${WORK}/embed -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK}/embed)
set(ENV{SDL_VIDEODRIVER} offscreen)
run(${WORK}/embed/loamap-embed ${PACK} --out ${WORK}/embed.png)
message("${out}")
file(SIZE ${WORK}/embed.png size)
if(size LESS 10000)
    message(FATAL_ERROR "the example's picture is only ${size} bytes")
endif()

# The follow-the-trace example: a route, a replayed drive, the follow camera, the maneuvers.
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/follow -B ${WORK}/follow -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK}/follow)
run(${WORK}/follow/loamap-follow ${PACK} 43.7330,7.4190 43.7440,7.4290 --out ${WORK}/follow.png)
message("${out}")
if(NOT out MATCHES "in +[0-9]+ m: (turn|roundabout)" OR NOT out MATCHES "in +[0-9]+ m: arrive"
   OR NOT out MATCHES "arrived: ")
    message(FATAL_ERROR "loamap-follow announced no maneuvers:\n${out}")
endif()
file(SIZE ${WORK}/follow.png size)
if(size LESS 10000)
    message(FATAL_ERROR "the follow example's picture is only ${size} bytes")
endif()

# The static library with the C++ API.
file(WRITE ${WORK}/static/CMakeLists.txt "cmake_minimum_required(VERSION 3.25)
project(static_check LANGUAGES CXX)
find_package(loamap REQUIRED)
add_executable(static_check main.cpp)
target_compile_features(static_check PRIVATE cxx_std_20)
target_link_libraries(static_check PRIVATE loamap::runtime_static)
")
file(WRITE ${WORK}/static/main.cpp "#include <loamap/pack/PackReader.h>
#include <cstdio>
int main(int, char **argv) {
    auto pack = loamap::pack::PackReader::open(argv[1]);
    if (!pack) return 1;
    std::printf(\"%zu LOAs\\\\n\", pack->manifest().loas.size());
    return pack->manifest().loas.empty() ? 1 : 0;
}
")
run(${CMAKE_COMMAND} -S ${WORK}/static -B ${WORK}/static/build -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK}/static/build)
run(${WORK}/static/build/static_check ${PACK})
message("static: ${out}")
