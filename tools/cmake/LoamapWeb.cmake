# SPDX-License-Identifier: MIT
# The WebAssembly build (tools/build-web.sh, docs/web.md): the same runtime sources as the
# desktop, compiled by Emscripten for WebGL 2, with the platform's web context, into
# loamap.js + loamap.wasm. Only the runtime: the preprocessor, tools and tests stay native.
#
# The compiled dependencies come from LOAMAP_WEB_DEPS, a prefix tools/build-web.sh fills from
# Debian's source packages (liblzma, Draco, meshoptimizer). The header-only ones are the host's
# Debian headers, seen through a folder of links to their own directories only: the host's
# /usr/include as a whole would shadow Emscripten's C library.
set(LOAMAP_WEB_DEPS "" CACHE PATH "Prefix of the Emscripten-built liblzma, Draco and meshoptimizer")
if(NOT EXISTS "${LOAMAP_WEB_DEPS}/lib/liblzma.a" OR NOT EXISTS "${LOAMAP_WEB_DEPS}/lib/libdraco.a")
    message(FATAL_ERROR "LOAMAP_WEB_DEPS (${LOAMAP_WEB_DEPS}) holds no Emscripten-built liblzma "
                        "and Draco: run tools/build-web.sh")
endif()

set(host_include "${CMAKE_BINARY_DIR}/host-include")
file(MAKE_DIRECTORY "${host_include}")
foreach(dir glm nlohmann tl boost)
    if(NOT EXISTS "/usr/include/${dir}")
        message(FATAL_ERROR "/usr/include/${dir} is missing: run tools/install-deps.sh")
    endif()
    file(CREATE_LINK "/usr/include/${dir}" "${host_include}/${dir}" SYMBOLIC)
endforeach()

function(loamap_web_headers name)
    add_library(${name} INTERFACE IMPORTED GLOBAL)
    set_target_properties(${name} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${host_include}")
endfunction()
loamap_web_headers(glm::glm)
loamap_web_headers(nlohmann_json::nlohmann_json)
loamap_web_headers(tl::expected)
loamap_web_headers(Boost::headers)
target_compile_definitions(glm::glm INTERFACE GLM_FORCE_EXPLICIT_CTOR)

function(loamap_web_archive name file)
    add_library(${name} STATIC IMPORTED GLOBAL)
    set_target_properties(${name} PROPERTIES IMPORTED_LOCATION "${LOAMAP_WEB_DEPS}/lib/${file}"
                                             INTERFACE_INCLUDE_DIRECTORIES "${LOAMAP_WEB_DEPS}/include")
endfunction()
loamap_web_archive(LibLZMA::LibLZMA liblzma.a)
target_compile_definitions(LibLZMA::LibLZMA INTERFACE LZMA_API_STATIC)
loamap_web_archive(draco::draco libdraco.a)
loamap_web_archive(meshoptimizer::meshoptimizer libmeshoptimizer.a)
# WebGL 2 is Emscripten's GLES 3; no threads without cross-origin isolation (the page works
# from any static file server), so tiles decode on the render thread.
add_library(PkgConfig::GLESV2 INTERFACE IMPORTED GLOBAL)
add_library(Threads::Threads INTERFACE IMPORTED GLOBAL)

# The C API catches what the runtime throws (a bad document, an allocation): exceptions on.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
include(EmbedShaders)
add_subdirectory(shaders_es)
add_subdirectory(runtime)
add_subdirectory(platform)
