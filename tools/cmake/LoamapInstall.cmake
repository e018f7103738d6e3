# SPDX-License-Identifier: MIT
# What `cmake --install` puts in a prefix, for apps that link loamap like any other
# library: the public headers; libloamap.so (the C API only: versioned soname, nothing but
# loamap_* exported); the static libloamap.a with the whole C++ API; a CMake package
# (find_package(loamap) -> loamap::runtime, the shared C API, and loamap::runtime_static) and
# loamap.pc for pkg-config.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The shared library: the static archives linked whole, behind a version script that keeps
# only the C API's symbols (C++ internals, Draco and meshoptimizer stay hidden).
file(WRITE ${CMAKE_BINARY_DIR}/loamap_shared.c "/* Every object comes from libloamap.a. */\ntypedef int loamap_shared_unit;\n")
add_library(loamap_shared SHARED ${CMAKE_BINARY_DIR}/loamap_shared.c)
target_link_libraries(loamap_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,loamap_runtime>")
target_include_directories(loamap_shared INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/runtime/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set(loamap_version_script ${CMAKE_SOURCE_DIR}/tools/cmake/loamap.map)
target_link_options(loamap_shared PRIVATE "LINKER:--version-script=${loamap_version_script}")
if(NOT LOAMAP_SANITIZE AND NOT LOAMAP_FUZZ) # sanitizer runtimes resolve at the executable
    target_link_options(loamap_shared PRIVATE "LINKER:--no-undefined")
endif()
set_target_properties(loamap_shared PROPERTIES
    OUTPUT_NAME loamap VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    LINK_DEPENDS ${loamap_version_script} LINKER_LANGUAGE CXX)
loamap_apply_policy(loamap_shared)
add_library(loamap::runtime_shared ALIAS loamap_shared)

# The headers an app needs. Those shared by the pack writer and reader (ear clipping, edge
# splitting, wood canopies, road ribbons, street points, prisms, varints, the byte cursor, the
# compressed streams, the GLB container, the decoded tile mesh, a pack's quality), the threads of the stages, plane geometry, the enum names of the tools,
# file helpers and the contract macros stay in the tree: no installed header includes them
# (InstallAndEmbed checks both).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/runtime/include/loamap
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h"
        PATTERN "EarClip.h" EXCLUDE PATTERN "EdgeSplit.h" EXCLUDE PATTERN "WoodCanopy.h" EXCLUDE
        PATTERN "Prisms.h" EXCLUDE PATTERN "Glb.h" EXCLUDE PATTERN "TileMesh.h" EXCLUDE
        PATTERN "Varint.h" EXCLUDE PATTERN "Bytes.h" EXCLUDE PATTERN "Compress.h" EXCLUDE
        PATTERN "RoadRibbon.h" EXCLUDE PATTERN "Streets.h" EXCLUDE
        PATTERN "Parallel.h" EXCLUDE PATTERN "Planar.h" EXCLUDE
        PATTERN "Names.h" EXCLUDE PATTERN "FileIo.h" EXCLUDE PATTERN "Check.h" EXCLUDE
        PATTERN "Args.h" EXCLUDE PATTERN "Quality.h" EXCLUDE)
install(TARGETS loamap_shared EXPORT loamapTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
install(TARGETS loamap_runtime loamap_codec loamap_format EXPORT loamapTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT loamapTargets NAMESPACE loamap::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/loamap)
configure_package_config_file(${CMAKE_SOURCE_DIR}/tools/cmake/loamapConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/loamapConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/loamap)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/loamapConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/loamapConfig.cmake ${CMAKE_BINARY_DIR}/loamapConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/loamap)
configure_file(${CMAKE_SOURCE_DIR}/tools/cmake/loamap.pc.in ${CMAKE_BINARY_DIR}/loamap.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/loamap.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
