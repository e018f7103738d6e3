# SPDX-License-Identifier: MIT
# CGAL lives only here, in an OBJECT library, so its slow templates compile once.
add_library(loamap_prep_cgal OBJECT src/cgal/Cgal.cpp)
target_link_libraries(loamap_prep_cgal PRIVATE CGAL::CGAL glm::glm loamap_format)
target_include_directories(loamap_prep_cgal PRIVATE src)
loamap_apply_policy(loamap_prep_cgal)
if(LOAMAP_SANITIZE_ADDRESS OR LOAMAP_FUZZ)
    # CGAL's arrangement iterators static_cast halfedge/face handles before UBSan's vptr check
    # can see the dynamic type ("downcast of address ... which does not point to an object of
    # type 'Face'" inside CGAL/Arrangement_2_iterators.h): a false positive in CGAL's headers.
    # As a source property: those flags come after the target's -fsanitize=undefined.
    set_source_files_properties(src/cgal/Cgal.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()

pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
# Label text: shaped and rasterized here, never in the runtime.
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)
pkg_check_modules(FRIBIDI REQUIRED IMPORTED_TARGET fribidi)

add_library(loamap_preprocessor STATIC
    src/cells/cells.cpp
    src/cells/thresholds.cpp
    src/cells/windows.cpp
    src/diag/RssPeaks.cpp
    src/features/buildings.cpp
    src/features/linework.cpp
    src/features/mesh.cpp
    src/features/roadnetwork.cpp
    src/features/scene.cpp
    src/features/sea.cpp
    src/features/versions.cpp
    src/generalize/generalize.cpp
    src/generalize/loascale.cpp
    src/geom/clip.cpp
    src/geom/order.cpp
    src/geom/polygon.cpp
    src/io/CityJsonGeometry.cpp
    src/io/CityJsonReader.cpp
    src/io/DemReader.cpp
    src/io/LocalFrame.cpp
    src/io/OsmPois.cpp
    src/io/OsmReader.cpp
    src/io/OsmTags.cpp
    src/io/Readers.cpp
    src/io/SurfaceMesh.cpp
    src/landmarks/landmarks.cpp
    src/model/building.cpp
    src/model/model.cpp
    src/pipeline/pipeline.cpp
    src/split/Lines.cpp
    src/split/Holding.cpp
    src/split/RecordHolder.cpp
    src/split/TileSpans.cpp
    src/split/WindowLines.cpp
    src/split/Split.cpp
    src/terrain/terrain.cpp
    src/text/Icons.cpp
    src/text/Labels.cpp
    src/text/Shaper.cpp
    src/tiles/codec/DracoEncoder.cpp
    src/tiles/codec/GlbWriter.cpp
    src/tiles/codec/MeshEncoders.cpp
    src/tiles/codec/MeshoptEncoder.cpp
    src/tiles/codec/PrismEncoder.cpp
    src/tiles/tiles.cpp
    $<TARGET_OBJECTS:loamap_prep_cgal>
)
add_library(loamap::preprocessor ALIAS loamap_preprocessor)
target_include_directories(loamap_preprocessor PUBLIC src ${OSMIUM_INCLUDE_DIR})
target_link_libraries(loamap_preprocessor
    PUBLIC loamap_format glm::glm
    PRIVATE CGAL::CGAL PkgConfig::GEOGRAPHICLIB PkgConfig::POLYCLIPPING PkgConfig::FREETYPE PkgConfig::HARFBUZZ PkgConfig::FRIBIDI GDAL::GDAL draco::draco meshoptimizer::meshoptimizer
            nlohmann_json::nlohmann_json
            ZLIB::ZLIB BZip2::BZip2 EXPAT::EXPAT ${LZ4_LIBRARY} Threads::Threads)
loamap_apply_policy(loamap_preprocessor)

# The command line both loamap-pack and loamap-pack-mpi parse and print.
add_library(loamap_pack_cli STATIC src/cli/PackCommand.cpp)
target_link_libraries(loamap_pack_cli PUBLIC loamap_preprocessor PRIVATE loamap_codec)
loamap_apply_policy(loamap_pack_cli)

add_executable(loamap-pack src/main.cpp)
target_link_libraries(loamap-pack PRIVATE loamap_pack_cli)
loamap_apply_policy(loamap-pack)
# GCC 12 reports a false stringop-overread inside libosmium's inlined builder code.
set_source_files_properties(src/io/OsmReader.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overread>")

# loamap-pack-mpi: the same pipeline on the ranks of an MPI job. Built when OpenMPI
# is installed (tools/install-deps.sh) and not in sanitizer or fuzz builds: OpenMPI's own
# allocations and threads are not clean under ASan/TSan; the split logic those builds check
# runs in-process (tests/unit/SplitTest.cpp).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND NOT LOAMAP_SANITIZE AND NOT LOAMAP_FUZZ)
    add_executable(loamap-pack-mpi src/mpi/main.cpp src/mpi/MpiSplit.cpp)
    target_link_libraries(loamap-pack-mpi PRIVATE loamap_pack_cli MPI::MPI_CXX)
    loamap_apply_policy(loamap-pack-mpi)
    set(LOAMAP_HAVE_MPI ON PARENT_SCOPE)
else()
    set(LOAMAP_HAVE_MPI OFF PARENT_SCOPE)
endif()
