# SPDX-License-Identifier: MIT
# loamap_format: the pack format and Result, std + liblzma only (no GL, no Draco). Shared by the
# runtime and the preprocessor so the format is defined once (Filament's filabridge).
add_library(loamap_format
    src/pack/Args.cpp
    src/pack/Check.cpp
    src/pack/Crc32.cpp
    src/pack/Compress.cpp
    src/pack/EarClip.cpp
    src/pack/FeatureColumns.cpp
    src/pack/FileIo.cpp
    src/pack/ContentColumns.cpp
    src/pack/LabelColumns.cpp
    src/pack/PackReader.cpp
    src/pack/PackSource.cpp
    src/pack/PackWriter.cpp
    src/pack/Result.cpp
    src/pack/RoadColumns.cpp
    src/pack/WoodCanopy.cpp
    src/pack/RoadRibbon.cpp
    src/pack/Streets.cpp
)
add_library(loamap::format ALIAS loamap_format)
target_include_directories(loamap_format PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:include>)
target_link_libraries(loamap_format PUBLIC tl::expected glm::glm PRIVATE LibLZMA::LibLZMA)
# Position-independent: the shared libloamap.so is linked from these archives.
set_target_properties(loamap_format PROPERTIES POSITION_INDEPENDENT_CODE ON)
loamap_apply_policy(loamap_format)

# loamap_codec: the tile codecs (Draco, meshopt and LOAMAP_prisms decoders; no GL) and what the
# decoded tiles say of a pack (its quality per LOA, loamap/pack/Quality.h). The runtime links it,
# and so does loamap-pack for its report.
add_library(loamap_codec STATIC
    src/codec/DracoDecoder.cpp
    src/codec/GlbContainer.cpp
    src/codec/MeshCodecs.cpp
    src/codec/MeshoptDecoder.cpp
    src/codec/PackQuality.cpp
    src/codec/PrismDecoder.cpp
    src/codec/RingSimplify.cpp
)
target_include_directories(loamap_codec PRIVATE src)
target_link_libraries(loamap_codec
    PUBLIC loamap_format glm::glm
    PRIVATE draco::draco meshoptimizer::meshoptimizer $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(loamap_codec PROPERTIES POSITION_INDEPENDENT_CODE ON)
loamap_apply_policy(loamap_codec)

# loamap_runtime: what apps embed. GLES3, GLM, the tile codecs (loamap_codec) and nlohmann-json (header only;
# tile glTF is parsed field by field, codec/GlbContainer.cpp).
add_library(loamap_runtime
    src/capi/loamap_c.cpp
    src/capi/loamap_content.cpp
    src/capi/loamap_frame.cpp
    src/capi/loamap_options.cpp
    src/capi/loamap_stream.cpp
    src/capi/loamap_store.cpp
    src/capi/loamap_version.cpp
    src/control/CameraController.cpp
    src/gl/Draw.cpp
    src/gl/Feedback.cpp
    src/gl/GlCheck.cpp
    src/gl/Objects.cpp
    src/labels/LabelLayer.cpp
    src/labels/LabelOrder.cpp
    src/labels/LabelPass.cpp
    src/labels/LabelPlacer.cpp
    src/labels/MarkerPass.cpp
    src/labels/PointLayouts.cpp
    src/landmarks/DeformationTexture.cpp
    src/landmarks/LandmarkFrame.cpp
    src/landmarks/LandmarkTable.cpp
    src/landmarks/LandmarkCages.cpp
    src/landmarks/Landmarks.cpp
    src/lens/LensField.cpp
    src/lens/LensStack.cpp
    src/lens/LensWeights.cpp
    src/loa/CityPass.cpp
    src/loa/FeatureStatePass.cpp
    src/loa/LoaSelection.cpp
    src/loa/SnapAnimation.cpp
    src/render/FrameUniforms.cpp
    src/render/GroundPass.cpp
    src/render/IdPass.cpp
    src/render/MapDrape.cpp
    src/render/MapGround.cpp
    src/render/MapShadows.cpp
    src/render/MapPrograms.cpp
    src/render/MapContent.cpp
    src/render/MapContext.cpp
    src/render/MapPacks.cpp
    src/render/MapFrame.cpp
    src/store/PackStore.cpp
    src/render/MapRenderer.cpp
    src/render/OptionKeys.cpp
    src/render/OptionValues.cpp
    src/render/OptionsCheck.cpp
    src/render/RendererProbe.cpp
    src/render/StyleJson.cpp
    src/route/RouteGeometry.cpp
    src/route/RouteOverlay.cpp
    src/route/RoadLinesPass.cpp
    src/route/RoutePass.cpp
    src/route/Maneuvers.cpp
    src/route/Router.cpp
    src/route/Choremes.cpp
    src/nav/LocationTrack.cpp
    src/nav/RouteTrack.cpp
    src/nav/PuckPass.cpp
    src/scene/FeatureTable.cpp
    src/scene/Geodesy.cpp
    src/scene/TileCache.cpp
    src/shadow/ShadowMap.cpp
    src/terrain/DrapeTexture.cpp
    src/terrain/LensMask.cpp
    src/terrain/StepTessellator.cpp
    src/terrain/SteppedTiles.cpp
    src/terrain/TerrainLod.cpp
    src/terrain/TerrainPass.cpp
    src/view/Camera.cpp
    src/view/Culling.cpp
    src/view/NonLinearView.cpp
    src/view/ViewAnimation.cpp
)
add_library(loamap::runtime ALIAS loamap_runtime)
target_include_directories(loamap_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include>
                                          PRIVATE src)
# Header-only and generated inputs are build-only: an installed static library needs none.
target_link_libraries(loamap_runtime
    PUBLIC loamap_format glm::glm
    PRIVATE loamap_codec $<BUILD_INTERFACE:loamap_shaders> PkgConfig::GLESV2
            $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> Threads::Threads $<BUILD_INTERFACE:Boost::headers>)
set_target_properties(loamap_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON OUTPUT_NAME loamap)
loamap_apply_policy(loamap_runtime)
set_source_files_properties(src/capi/loamap_version.cpp PROPERTIES
    COMPILE_DEFINITIONS LOAMAP_VERSION_STRING="${PROJECT_VERSION}")

if(EMSCRIPTEN) # the browser build: the runtime alone (tools/cmake/LoamapWeb.cmake)
    return()
endif()

# loamap_internal_headers: the runtime's own headers (runtime/src) for tests that check a room
# from inside. Only tests link it; tools, examples and the preprocessor see runtime/include and
# loamap_testing's headers, nothing of runtime/src.
add_library(loamap_internal_headers INTERFACE)
target_include_directories(loamap_internal_headers INTERFACE src)
target_link_libraries(loamap_internal_headers INTERFACE loamap_runtime loamap_codec loamap_shaders PkgConfig::GLESV2
                                                        nlohmann_json::nlohmann_json)

# loamap_testing: what the in-tree tools and tests need beyond the app API (docs/architecture.md,
# "Doors"): the minimal mesh renderer, synthetic scenes, the renderer inspector, the tools' GL
# helpers (pixel overlay, frame end) and tile decoding. Its headers are testing/include only; it
# reads runtime/src privately. Not part of the phone runtime, never installed.
add_library(loamap_testing STATIC
    testing/src/GlFrame.cpp
    testing/src/Mesh.cpp
    testing/src/MeshRenderer.cpp
    testing/src/PixelOverlay.cpp
    testing/src/RendererInspector.cpp
    testing/src/TestScenes.cpp
    testing/src/Tiles.cpp
)
target_include_directories(loamap_testing PUBLIC testing/include PRIVATE src)
target_link_libraries(loamap_testing PUBLIC loamap_runtime loamap_codec
                                     PRIVATE loamap_shaders PkgConfig::GLESV2 nlohmann_json::nlohmann_json)
loamap_apply_policy(loamap_testing)
