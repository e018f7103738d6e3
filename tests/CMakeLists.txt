# SPDX-License-Identifier: MIT
include(GoogleTest)

# Unit tests: no GL context needed (ctest -L unit).
add_executable(loamap_unit_tests
    unit/ArgsTest.cpp
    unit/CameraControllerTest.cpp
    unit/CameraTest.cpp
    unit/CheckTest.cpp
    unit/FeatureRangesTest.cpp
    unit/IsocontourTest.cpp
    unit/LandmarksTest.cpp
    unit/LensRouteTest.cpp
    unit/MeshTest.cpp
    unit/NavigationTest.cpp
    unit/NonLinearViewTest.cpp
    unit/ParallelTest.cpp
    unit/RoomsTest.cpp
    unit/ShaderInterfaceTest.cpp
    unit/SoftwareHeapTest.cpp
    unit/StyleJsonTest.cpp
)
target_include_directories(loamap_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/shaders_es)
target_compile_definitions(loamap_unit_tests PRIVATE LOAMAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                              LOAMAP_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders_es")
target_link_libraries(loamap_unit_tests PRIVATE loamap_runtime loamap_internal_headers loamap_tools_common loamap_platform
                                                PkgConfig::GLESV2 GTest::gtest_main)
loamap_apply_policy(loamap_unit_tests)
gtest_discover_tests(loamap_unit_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)

# GL and render tests: need an EGL context (Mesa llvmpipe through EGL surfaceless in CI).
add_executable(loamap_gl_tests
    gl/CApiContentGLTest.cpp
    gl/CApiGLTest.cpp
    gl/CApiLifeGLTest.cpp
    gl/CApiOptionsGLTest.cpp
    gl/EglContextGLTest.cpp
    gl/ShaderProgramsGLTest.cpp
    gl/capi_c_check.c
    render/BoxRenderGLTest.cpp
    render/ContextLossGLTest.cpp
    render/FarVersionsGLTest.cpp
    render/FeatureRangesGLTest.cpp
    render/FramingGLTest.cpp
    render/GroundGLTest.cpp
    render/MapRenderGLTest.cpp
    render/PuckGLTest.cpp
    render/GroundGLTest.cpp
    render/PackStoreGLTest.cpp
    render/RegionsGLTest.cpp
    render/RegionLandmarksGLTest.cpp
    render/RouteLensGLTest.cpp
    render/LandmarkGLTest.cpp
    render/LandmarkCageGLTest.cpp
    render/ModelLandmarkGLTest.cpp
    render/ContentGLTest.cpp
    render/LabelGLTest.cpp
    render/NonLinearViewGLTest.cpp
    render/SnapGLTest.cpp
    render/StreamGLTest.cpp
    render/StyleGLTest.cpp
    render/ShadowGLTest.cpp
    render/TerrainGLTest.cpp
    render/ViewerGLTest.cpp
    render/RenderHarness.cpp
    render/TestPacks.cpp
)
# What a test binary with GL tests needs: the harness's paths and every library.
function(loamap_gl_test_setup target)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE
        LOAMAP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
        LOAMAP_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
        LOAMAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        LOAMAP_SAMPLE_PACK="${CMAKE_BINARY_DIR}/test-output/monaco.loapack")
    target_link_libraries(${target} PRIVATE loamap_runtime loamap_internal_headers
        loamap_tools_common loamap_view_core loamap_shaders loamap_preprocessor loamap_testing
        PkgConfig::GLESV2 GTest::gtest_main)
    loamap_apply_policy(${target})
endfunction()
loamap_gl_test_setup(loamap_gl_tests)
gtest_discover_tests(loamap_gl_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)

# A deliberately broken shader must fail the shader pipeline with glslangValidator's message.
add_test(NAME shader_pipeline_rejects_broken_shader
    COMMAND ${CMAKE_COMMAND} -DNAME=broken -DVERT=broken.vert -DFRAG=broken.frag
            -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/shaders
            -DOUT_DIR=${CMAKE_BINARY_DIR}/test-output/broken-shader
            -DGLSLANG=${GLSLANG_VALIDATOR} -P ${LOAMAP_EMBED_SCRIPT})
set_tests_properties(shader_pipeline_rejects_broken_shader PROPERTIES
    LABELS unit
    PASS_REGULAR_EXPRESSION "glslangValidator rejected broken.frag.*undeclared_color")

# The tools run end to end.
add_test(NAME loamap_render_box
    COMMAND loamap-render box --width 160 --height 120 -o ${CMAKE_BINARY_DIR}/test-output/cli_box.png)
set_tests_properties(loamap_render_box PROPERTIES LABELS gl)
add_test(NAME loamap_render_rejects_bad_args COMMAND loamap-render box --width abc -o x.png)
set_tests_properties(loamap_render_rejects_bad_args PROPERTIES LABELS unit WILL_FAIL TRUE)

# Each EGL platform, forced: it either renders or fails with a message naming that platform
# (never a crash). Which one works depends on the machine: llvmpipe CI has surfaceless only.
foreach(platform device surfaceless pbuffer)
    add_test(NAME egl_platform_${platform}
        COMMAND loamap-render box --width 32 --height 32 -o ${CMAKE_BINARY_DIR}/test-output/egl_${platform}.png)
    set_tests_properties(egl_platform_${platform} PROPERTIES
        LABELS gl ENVIRONMENT LOAMAP_EGL_PLATFORM=${platform}
        PASS_REGULAR_EXPRESSION "via EGL ${platform}[)]|\n  ${platform}: ")
endforeach()

# Preprocessor and pack-format tests (no GL).
add_executable(loamap_prep_tests
    fuzz/PackReaderFuzz.cpp
    unit/ClipTest.cpp
    unit/CityJsonTest.cpp
    unit/CoastTest.cpp
    unit/CellWindowsTest.cpp
    unit/CompactPackTest.cpp
    unit/LoaReachTest.cpp
    unit/SkylineTest.cpp
    unit/QualityTest.cpp
    unit/EarClipTest.cpp
    unit/LeftOutTrianglesTest.cpp
    unit/FuzzReplayTest.cpp
    unit/GeneralizeTest.cpp
    unit/GeodesyTest.cpp
    unit/HostileOsmTest.cpp
    unit/LabelTextTest.cpp
    unit/PackFormatTest.cpp
    unit/PoiTest.cpp
    unit/RealCityTest.cpp
    unit/RoadNetworkTest.cpp
    unit/ManeuverTest.cpp
    unit/RouteTest.cpp
    unit/ChoremeTest.cpp
    unit/PeaksTest.cpp
    unit/SplitLinesTest.cpp
    unit/SplitShardTest.cpp
    unit/SplitTest.cpp
    unit/TerrainPackTest.cpp
)
target_compile_definitions(loamap_prep_tests PRIVATE LOAMAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                     LOAMAP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                     LOAMAP_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
target_link_libraries(loamap_prep_tests PRIVATE loamap_preprocessor loamap_testing loamap_internal_headers
                                                GTest::gtest_main)
loamap_apply_policy(loamap_prep_tests)
gtest_discover_tests(loamap_prep_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)

# End to end on the real data: pack, loamap-inspect --verify --extract, then the Khronos glTF
# validator over every extracted tile.
find_program(NODE_EXECUTABLE node)
# loamap_pack_tests(<name> <loamap-pack args...>): defines the fixture <name>_pack.
function(loamap_pack_tests name)
    set(pack ${CMAKE_BINARY_DIR}/test-output/${name}.loapack)
    set(glb ${CMAKE_BINARY_DIR}/test-output/${name}-glb)
    add_test(NAME pack_${name} COMMAND loamap-pack ${ARGN} -o ${pack})
    set_tests_properties(pack_${name} PROPERTIES LABELS unit FIXTURES_SETUP ${name}_pack)
    # A fresh directory: tiles of an earlier build must not reach the validator.
    add_test(NAME clean_glb_${name} COMMAND ${CMAKE_COMMAND} -E rm -rf ${glb})
    set_tests_properties(clean_glb_${name} PROPERTIES LABELS unit FIXTURES_SETUP ${name}_clean)
    add_test(NAME inspect_verify_${name} COMMAND loamap-inspect ${pack} --verify --extract ${glb})
    set_tests_properties(inspect_verify_${name} PROPERTIES LABELS unit
                         FIXTURES_REQUIRED "${name}_pack;${name}_clean" FIXTURES_SETUP ${name}_glb)
    # The feature list: one JSON object per feature, with the keys docs/pack-format.md names.
    add_test(NAME inspect_features_${name} COMMAND loamap-inspect ${pack} --features)
    set_tests_properties(inspect_features_${name} PROPERTIES LABELS unit FIXTURES_REQUIRED ${name}_pack
        PASS_REGULAR_EXPRESSION "\"id\": [0-9]+, \"osm_id\": -?[0-9]+, \"kind\": \"[a-z_]+\", \"loa\": [0-9]+, \"last_loa\": [0-9]+, \"centroid_m\": \\[[^]]+\\], \"bbox_m\": \\[[^]]+\\], \"height_m\": [-0-9.e]+, \"name\": \"[^\"]*\", \"source\": \"(osm|cityjson)\", \"lod\": (null|\"[0-9.]+\"), \"geometry\": \"(model|extruded)\"}")
    if(NODE_EXECUTABLE)
        add_test(NAME gltf_validator_${name}_tiles
                 COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/gltf-validate/validate.js ${glb})
        set_tests_properties(gltf_validator_${name}_tiles PROPERTIES LABELS unit FIXTURES_REQUIRED ${name}_glb
                                                                     SKIP_RETURN_CODE 77)
    endif()
endfunction()
set(sample_pack ${CMAKE_BINARY_DIR}/test-output/monaco.loapack)
loamap_pack_tests(monaco ${CMAKE_CURRENT_SOURCE_DIR}/data/osm/monaco-latest.osm.pbf
                  --report ${CMAKE_BINARY_DIR}/test-output/monaco-report.json)
loamap_pack_tests(helsinki ${CMAKE_CURRENT_SOURCE_DIR}/data/osm/Helsinki.osm.pbf --half-widths 2,4,5,6,8,12,4,5,1)
# The road network: one JSON object per road, with the keys docs/tools.md names.
add_test(NAME inspect_roads_monaco COMMAND loamap-inspect ${sample_pack} --roads)
set_tests_properties(inspect_roads_monaco PROPERTIES LABELS unit FIXTURES_REQUIRED monaco_pack
    PASS_REGULAR_EXPRESSION "\"id\": [0-9]+, \"osm_id\": -?[0-9]+, \"class\": [0-5], \"name\": \"[^\"]+\", \"loas\": \\[[0-9]+, [0-9]+\\], \"points_m\": \\[\\[[-0-9.e]+, [-0-9.e]+\\], \\[")
# The pack is byte-identical for any thread count (the sample pack uses the hardware's).
foreach(n 1 8)
    add_test(NAME pack_monaco_threads_${n}
             COMMAND loamap-pack ${CMAKE_CURRENT_SOURCE_DIR}/data/osm/monaco-latest.osm.pbf --threads ${n}
                     -o ${CMAKE_BINARY_DIR}/test-output/monaco-threads-${n}.loapack)
    set_tests_properties(pack_monaco_threads_${n} PROPERTIES LABELS unit FIXTURES_SETUP monaco_threads_${n})
    add_test(NAME pack_identical_with_${n}_threads
             COMMAND ${CMAKE_COMMAND} -E compare_files ${sample_pack} ${CMAKE_BINARY_DIR}/test-output/monaco-threads-${n}.loapack)
    set_tests_properties(pack_identical_with_${n}_threads PROPERTIES LABELS "unit;threads"
                         FIXTURES_REQUIRED "monaco_pack;monaco_threads_${n}")
endforeach()
# CityJSON: LoD1 Delft with roads and land use, LoD2 Zürich with building parts.
loamap_pack_tests(delft ${CMAKE_CURRENT_SOURCE_DIR}/data/cityjson/delft.json)
loamap_pack_tests(zurich ${CMAKE_CURRENT_SOURCE_DIR}/data/cityjson/zurich_subset_lod2.json)
# Every building as its own LoD2 mesh, in Draco tiles: the validator sees the model's meshes.
loamap_pack_tests(zurich-all ${CMAKE_CURRENT_SOURCE_DIR}/data/cityjson/zurich_subset_lod2.json
                  --model-geometry all --city-geometry mesh)
# Its landmarks say where they come from.
add_test(NAME inspect_features_zurich_sources
         COMMAND loamap-inspect ${CMAKE_BINARY_DIR}/test-output/zurich.loapack --features)
set_tests_properties(inspect_features_zurich_sources PROPERTIES LABELS unit FIXTURES_REQUIRED zurich_pack
    PASS_REGULAR_EXPRESSION "\"kind\": \"landmark\"[^}]*\"source\": \"cityjson\", \"lod\": \"2\", \"geometry\": \"model\"")
set(terrain_pack ${CMAKE_BINARY_DIR}/test-output/monaco-terrain.loapack)
loamap_pack_tests(monaco-terrain ${CMAKE_CURRENT_SOURCE_DIR}/data/osm/monaco-latest.osm.pbf
                  --dem ${CMAKE_CURRENT_SOURCE_DIR}/data/dem/N43E007.hgt)
add_test(NAME render_monaco_terrain_stepped
         COMMAND loamap-render ${terrain_pack} --terrain stepped --levels 12 --terrain-style tanaka --width 160
                 --height 120 -o ${CMAKE_BINARY_DIR}/test-output/monaco_terrain_stepped.png)
set_tests_properties(render_monaco_terrain_stepped PROPERTIES LABELS gl FIXTURES_REQUIRED monaco-terrain_pack)
add_test(NAME pack_terrain_only COMMAND loamap-pack --dem ${CMAKE_CURRENT_SOURCE_DIR}/data/dem/N41E001.hgt
                                        --bbox 1.78,41.58,1.86,41.62 -o ${CMAKE_BINARY_DIR}/test-output/terrain-only.loapack)
set_tests_properties(pack_terrain_only PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "terrain: [0-9]+ tiles")
# A landmark id list file (way ids as w123) is read and bad lines are rejected.
file(WRITE ${CMAKE_BINARY_DIR}/test-output/bad-ids.txt "w12\nnot-an-id\n")
add_test(NAME pack_rejects_bad_landmark_list
         COMMAND loamap-pack ${CMAKE_CURRENT_SOURCE_DIR}/data/osm/monaco-latest.osm.pbf -o ${CMAKE_BINARY_DIR}/test-output/never2.loapack
                 --landmarks-file ${CMAKE_BINARY_DIR}/test-output/bad-ids.txt)
set_tests_properties(pack_rejects_bad_landmark_list PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "bad-ids.txt: line 2: not an OSM id")
add_test(NAME render_center_and_packs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CenterMatchesLookAt.sh $<TARGET_FILE:loamap-render>
                 $<TARGET_FILE:loamap-inspect> ${sample_pack} ${CMAKE_BINARY_DIR}/test-output/center)
set_tests_properties(render_center_and_packs PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)
add_test(NAME render_monaco_loa1 COMMAND loamap-render ${sample_pack} --loa 1 --pitch 60 --width 320 --height 240
                                         -o ${CMAKE_BINARY_DIR}/test-output/monaco_loa1.png)
set_tests_properties(render_monaco_loa1 PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)
add_test(NAME render_monaco_night COMMAND loamap-render ${sample_pack} --style night --pitch 50 --width 320 --height 240
                                          -o ${CMAKE_BINARY_DIR}/test-output/monaco_night.png)
set_tests_properties(render_monaco_night PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)
add_test(NAME render_rejects_bad_style
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:loamap-render>|box|-o|${CMAKE_BINARY_DIR}/test-output/never-styled.png|--style|${CMAKE_CURRENT_SOURCE_DIR}/data/style/typo.json"
                 "-DREGEX=typo.json: --style: style: unknown key 'watr' in 'style.kinds' .did you mean 'water'.."
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
set_tests_properties(render_rejects_bad_style PROPERTIES LABELS unit)
# Every option is spelled once (the table in cli/PackCommand.cpp): docs/cli.md is generated from
# it, and --help and the page list the same options.
add_test(NAME cli_doc_matches_options
         COMMAND ${CMAKE_COMMAND} -DPACK=$<TARGET_FILE:loamap-pack> -DDOC=${CMAKE_SOURCE_DIR}/docs/cli.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CliDoc.cmake)
set_tests_properties(cli_doc_matches_options PROPERTIES LABELS unit)
add_test(NAME style_doc_matches_keys
         COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:loamap-render> -DDOC=${CMAKE_SOURCE_DIR}/docs/style.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/StyleDoc.cmake)
set_tests_properties(style_doc_matches_keys PROPERTIES LABELS unit)
add_test(NAME pack_rejects_unknown_codec
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:loamap-pack>|${CMAKE_CURRENT_SOURCE_DIR}/data/osm/monaco-latest.osm.pbf|--codec|lzma|-o|${CMAKE_BINARY_DIR}/test-output/never3.loapack"
                 "-DREGEX=--codec: unknown tile codec 'lzma' .known: draco, meshopt."
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
set_tests_properties(pack_rejects_unknown_codec PROPERTIES LABELS unit)
add_test(NAME pack_quiet_prints_nothing
         COMMAND ${CMAKE_COMMAND} -DPACK=$<TARGET_FILE:loamap-pack>
                 -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/osm/monaco-latest.osm.pbf
                 -DOUT=${CMAKE_BINARY_DIR}/test-output/quiet
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/QuietPack.cmake)
set_tests_properties(pack_quiet_prints_nothing PROPERTIES LABELS unit)
add_test(NAME pack_rejects_non_osm COMMAND loamap-pack ${CMAKE_CURRENT_SOURCE_DIR}/data/shaders/broken.frag
                                           -o ${CMAKE_BINARY_DIR}/test-output/never.loapack)
set_tests_properties(pack_rejects_non_osm PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "broken.frag: cannot read as OSM")
# Routes and lenses end to end: a route across the sample with its corridor and a
# camera lens renders; a malformed GeoJSON and a far route end are errors naming the problem.
add_test(NAME render_monaco_route
         COMMAND loamap-render ${sample_pack} --route-from 43.7330,7.4190 --route-to 43.7440,7.4290
                 --route-json ${CMAKE_BINARY_DIR}/test-output/route.json --camera-lens 200
                 --distance 2500 --pitch 60 --width 320 --height 240 -o ${CMAKE_BINARY_DIR}/test-output/monaco_route.png)
set_tests_properties(render_monaco_route PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                                                    PASS_REGULAR_EXPRESSION "route: [0-9]+ m, [0-9]+ points [(]driving[)]")
add_test(NAME render_monaco_geojson_route
         COMMAND loamap-render ${sample_pack} --route ${CMAKE_SOURCE_DIR}/examples/monaco-route.geojson
                 --view birdseye --width 320 --height 240 -o ${CMAKE_BINARY_DIR}/test-output/monaco_geojson_route.png)
set_tests_properties(render_monaco_geojson_route PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)
file(WRITE ${CMAKE_BINARY_DIR}/test-output/bad-route.geojson "{\"type\": \"LineString\", \"coordinates\": [[7.42, 43.73]")
add_test(NAME render_rejects_malformed_geojson
         COMMAND loamap-render ${sample_pack} --route ${CMAKE_BINARY_DIR}/test-output/bad-route.geojson
                 -o ${CMAKE_BINARY_DIR}/test-output/never.png)
set_tests_properties(render_rejects_malformed_geojson PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                     PASS_REGULAR_EXPRESSION "bad-route.geojson: GeoJSON route: not valid JSON")
add_test(NAME render_rejects_far_route_end
         COMMAND loamap-render ${sample_pack} --route-from 43.70,7.30 --route-to 43.7440,7.4290
                 -o ${CMAKE_BINARY_DIR}/test-output/never.png)
set_tests_properties(render_rejects_far_route_end PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                     PASS_REGULAR_EXPRESSION "route start is [0-9]+ m from the nearest usable road [(]limit 500 m[)]")

# Benchmarks (Google Benchmark): report, never assert. Not run by ctest except a smoke run.
add_executable(loamap-bench bench/PackBench.cpp bench/FrameBench.cpp bench/LabelBench.cpp
                            bench/ContentBench.cpp bench/ColdBench.cpp bench/IsoTableBench.cpp bench/AbBench.cpp
                            bench/ArchipelagoBench.cpp bench/CellWindowBench.cpp)
target_include_directories(loamap-bench PRIVATE bench)
target_compile_definitions(loamap-bench PRIVATE LOAMAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(loamap-bench PRIVATE loamap_preprocessor loamap_tools_common loamap_internal_headers
                                           PkgConfig::GLESV2 benchmark::benchmark)
loamap_apply_policy(loamap-bench)
add_test(NAME bench_smoke COMMAND loamap-bench --pack-only ${CMAKE_CURRENT_SOURCE_DIR}/data/osm/Helsinki.osm.pbf
                                  --benchmark_filter=pack/read_osm)
set_tests_properties(bench_smoke PROPERTIES LABELS unit)
add_test(NAME bench_frames_smoke COMMAND loamap-bench ${sample_pack} --frames 4 --width 160 --height 120)
set_tests_properties(bench_frames_smoke PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                                                   PASS_REGULAR_EXPRESSION "\"frame_ms_median\": [0-9.]+")
add_test(NAME bench_labels_smoke COMMAND loamap-bench ${sample_pack} --frames 4 --width 160 --height 120 --labels on)
set_tests_properties(bench_labels_smoke PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                                                   PASS_REGULAR_EXPRESSION "\"label_frame_ratio\": [0-9.]+")
add_test(NAME bench_content_smoke COMMAND loamap-bench ${sample_pack} --frames 4 --width 160 --height 120 --content on)
set_tests_properties(bench_content_smoke PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                                                    PASS_REGULAR_EXPRESSION "\"content_frame_ratio\": [0-9.]+")
add_test(NAME bench_ab_smoke COMMAND loamap-bench ${sample_pack} --frames 4 --width 160 --height 120
                                     --ab "{\"landmarks\": {\"enabled\": false}}")
set_tests_properties(bench_ab_smoke PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                                               PASS_REGULAR_EXPRESSION "\"b_over_a\": [0-9.]+")
add_test(NAME bench_cold_smoke COMMAND loamap-bench ${sample_pack} --cold 1 --width 160 --height 120)
set_tests_properties(bench_cold_smoke PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                                                 PASS_REGULAR_EXPRESSION "\"first_picture_ms_median\": [0-9.]+")
add_test(NAME render_monaco_labels
         COMMAND loamap-render ${sample_pack} --distance 900 --pitch 40 --width 320 --height 240 --labels on
                 --labels-json ${CMAKE_BINARY_DIR}/test-output/labels.json -o ${CMAKE_BINARY_DIR}/test-output/monaco_labels.png)
set_tests_properties(render_monaco_labels PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)
add_test(NAME render_monaco_landmarks
         COMMAND loamap-render ${sample_pack} --distance 1500 --pitch 45 --width 320 --height 240
                 --landmarks-json ${CMAKE_BINARY_DIR}/test-output/landmarks.json
                 -o ${CMAKE_BINARY_DIR}/test-output/monaco_landmarks.png)
set_tests_properties(render_monaco_landmarks PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                                                        FIXTURES_SETUP monaco_landmarks_json)
add_test(NAME landmarks_json_monaco
         COMMAND ${CMAKE_COMMAND} -DFILE=${CMAKE_BINARY_DIR}/test-output/landmarks.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/LandmarksJson.cmake)
set_tests_properties(landmarks_json_monaco PROPERTIES LABELS unit FIXTURES_REQUIRED monaco_landmarks_json)
add_test(NAME bench_route_smoke COMMAND loamap-bench ${sample_pack} --frames 4 --width 160 --height 120
                                        --route-from 43.7330,7.4190 --route-to 43.7440,7.4290)
set_tests_properties(bench_route_smoke PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                                                  PASS_REGULAR_EXPRESSION "\"route_frame_ratio\": [0-9.]+")

# The soak: a random camera walk with small budgets and mode switches (tools/test.sh runs a
# longer one; `loamap-soak PACK --frames 10000` is the full soak).
# K x K copies of an OSM extract, for the line-sharding bench (tools/bench-mpi-lines.sh).
add_executable(loamap-tile-osm bench/TileOsm.cpp)
target_link_libraries(loamap-tile-osm PRIVATE ZLIB::ZLIB BZip2::BZip2 EXPAT::EXPAT ${LZ4_LIBRARY}
                                              Threads::Threads)
loamap_apply_policy(loamap-tile-osm)
set_source_files_properties(bench/TileOsm.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overread>")

add_executable(loamap-soak bench/Soak.cpp)
target_link_libraries(loamap-soak PRIVATE loamap_tools_common PkgConfig::GLESV2)
loamap_apply_policy(loamap-soak)
add_test(NAME soak_short COMMAND loamap-soak ${sample_pack} --frames 150 --gpu-mib 16 --cpu-mib 8)
set_tests_properties(soak_short PROPERTIES LABELS "gl;threads" FIXTURES_REQUIRED monaco_pack)
# Streaming over HTTP: nginx from Debian serving the sample on 127.0.0.1, the fault proxy in
# front of it (every way of failing at 10 % of requests, in turn), a dead server, a corrupted
# disk cache; each streamed picture byte-identical to the local file's. About 60 s.
add_executable(loamap-fault-proxy http/FaultProxy.cpp)
target_link_libraries(loamap-fault-proxy PRIVATE loamap_format)
loamap_apply_policy(loamap-fault-proxy)
add_test(NAME streaming_http COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/http/streaming-test.sh
         $<TARGET_FILE:loamap-render> $<TARGET_FILE:loamap-fault-proxy> ${sample_pack}
         ${CMAKE_BINARY_DIR}/test-output/http)
set_tests_properties(streaming_http PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)

# An app's life: 2,100 frames, the GL context replaced every 300 (the settled frame after each
# restore byte-identical to the one before) and the caches trimmed every 200; RSS flat. About
# 70 s on 2 cores. Under a sanitizer (LeakSanitizer checks the leaks) 900 frames: 3 losses.
set(soak_life_frames 2100)
if(LOAMAP_SANITIZE)
    set(soak_life_frames 900)
endif()
add_test(NAME soak_context_loss COMMAND loamap-soak ${sample_pack} --frames ${soak_life_frames}
         --frame-ms 4 --width 160 --height 120 --context-loss-every 300 --trim-every 200)
set_tests_properties(soak_context_loss PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)

# The threaded parts, as their own entries so the TSan build (tools/test.sh) runs just these:
# parallelFor, the step tessellation's thread independence, the decode workers (and the C API's
# thread rules with context loss and trims), the packer's
# stages at several thread counts, the work split with ranks as threads (SplitTest).
# The TSan build compiles just their sources into loamap_threads_tests (the other tests' sources
# are most of a sanitizer build's compile time); the other builds run them from the usual tests.
set(threads_unit_bin loamap_unit_tests)
set(threads_gl_bin loamap_gl_tests)
set(threads_prep_bin loamap_prep_tests)
if(LOAMAP_SANITIZE STREQUAL "thread")
    add_executable(loamap_threads_tests
        unit/ParallelTest.cpp
        unit/IsocontourTest.cpp
        render/MapRenderGLTest.cpp
        gl/CApiLifeGLTest.cpp
        unit/RealCityTest.cpp
        unit/GeneralizeTest.cpp
        unit/SplitTest.cpp
        render/RenderHarness.cpp
        render/TestPacks.cpp
    )
    loamap_gl_test_setup(loamap_threads_tests)
    set(threads_unit_bin loamap_threads_tests)
    set(threads_gl_bin loamap_threads_tests)
    set(threads_prep_bin loamap_threads_tests)
endif()
add_test(NAME threads_unit COMMAND ${threads_unit_bin} --gtest_filter=ParallelTest.*:IsocontourTest.OutputDoesNotDependOnThreadCount)
add_test(NAME threads_gl COMMAND ${threads_gl_bin}
         --gtest_filter=MapRenderGLTest.MemoryBudgetIsNeverExceeded:MapRenderGLTest.DecodeThreadsChangeRestartsTheDecoders:CApiLifeGLTest.ThreadRulesAsDocumented)
add_test(NAME threads_prep COMMAND ${threads_prep_bin} --gtest_filter=RealCityTest.PackIsByteIdenticalForIdenticalInput:RealCityTest.MonacoPacksAndRoundTrips:GeneralizeTest.ArrangementFaces*:SplitTest.*)
if(LOAMAP_SANITIZE STREQUAL "thread")
    # ThreadSanitizer's deadlock detector follows at most 64 locks held by one thread, and Mesa's
    # EGL holds more while it replaces a context after the earlier tests' renderers: its CHECK
    # aborts the run. Races are still reported; lock orders are checked by the other tests.
    set_tests_properties(threads_gl PROPERTIES ENVIRONMENT
        "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:detect_deadlocks=0:suppressions=${CMAKE_SOURCE_DIR}/tools/sanitizers/tsan.supp")
endif()
set_tests_properties(threads_unit threads_prep PROPERTIES LABELS threads)
set_tests_properties(threads_gl PROPERTIES LABELS "gl;threads" FIXTURES_REQUIRED monaco_pack)

# libFuzzer (clang only): tools/test.sh builds this in build-fuzz/ and runs it for a bounded time.
if(LOAMAP_FUZZ)
    add_executable(loamap_pack_fuzz fuzz/PackReaderFuzz.cpp)
    target_compile_options(loamap_pack_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(loamap_pack_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(loamap_pack_fuzz PRIVATE loamap_testing loamap_internal_headers)
    loamap_apply_policy(loamap_pack_fuzz)
    # The preprocessor's readers: OSM (libosmium, then the whole pipeline on small inputs),
    # DEM (GDAL in-memory files) and CityJSON (then the pipeline on small inputs).
    foreach(target osm dem cityjson)
        if(target STREQUAL "osm")
            set(src fuzz/OsmReaderFuzz.cpp)
        elseif(target STREQUAL "cityjson")
            set(src fuzz/CityJsonReaderFuzz.cpp)
        else()
            set(src fuzz/DemReaderFuzz.cpp)
        endif()
        add_executable(loamap_${target}_fuzz ${src})
        target_compile_options(loamap_${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
        target_link_options(loamap_${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
        target_link_libraries(loamap_${target}_fuzz PRIVATE loamap_preprocessor GDAL::GDAL)
        loamap_apply_policy(loamap_${target}_fuzz)
    endforeach()
endif()
include(tools.cmake)

# loamap-pack-mpi: 2 and 3 ranks give loamap-pack's bytes on the bundled cities (with
# terrain, and with mesh tiles); bad input and a lost rank fail without leaving a pack.
if(LOAMAP_HAVE_MPI)
    set(mpi_script -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DPACK=$<TARGET_FILE:loamap-pack>
                   -DPACK_MPI=$<TARGET_FILE:loamap-pack-mpi>)
    set(osm ${CMAKE_CURRENT_SOURCE_DIR}/data/osm)
    function(loamap_mpi_test name np args)
        add_test(NAME mpi_${name}_np${np}
                 COMMAND ${CMAKE_COMMAND} ${mpi_script} -DNP=${np} "-DARGS=${args}" ${ARGN}
                         -DOUT=${CMAKE_BINARY_DIR}/test-output/mpi-${name}-np${np}
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/MpiPack.cmake)
        set_tests_properties(mpi_${name}_np${np} PROPERTIES LABELS "unit;mpi" TIMEOUT 300)
    endfunction()
    foreach(np 2 3)
        loamap_mpi_test(monaco ${np} "${osm}/monaco-latest.osm.pbf" -DMODE=match)
        loamap_mpi_test(helsinki ${np} "${osm}/Helsinki.osm.pbf" -DMODE=match)
    endforeach()
    # 23k buildings (the osrm extract): most cells, blocks and tiles cross rank boundaries.
    loamap_mpi_test(monaco_osrm 2 "${osm}/monaco.osm.pbf" -DMODE=match)
    # Cells in windows (cells/windows.h): a small budget puts the finest thresholds in 4^3 and 4^2
    # windows, computed on every rank, and faces go on through every round.
    loamap_mpi_test(monaco_windows 3 "${osm}/monaco-latest.osm.pbf|--cell-window-vertices|500"
                    -DMODE=match)
    loamap_mpi_test(monaco_osrm_windows 2 "${osm}/monaco.osm.pbf|--cell-window-vertices|2000"
                    -DMODE=match)
    # Each rank but 0 keeps its own lines and borrows those its windows reach
    # (split/Lines.cpp): the ranks of one node sharing a counter, and every rank a group of its
    # own (as one rank per node).
    loamap_mpi_test(monaco_own_lines 3 "${osm}/monaco-latest.osm.pbf|--cell-window-vertices|500"
                    -DMODE=match -DOWN_LINES=1 -DNODE_COUNTER=0)
    loamap_mpi_test(monaco_osrm_own_lines 2 "${osm}/monaco.osm.pbf|--cell-window-vertices|2000"
                    -DMODE=match -DOWN_LINES=1)
    loamap_mpi_test(helsinki_own_lines 3 "${osm}/Helsinki.osm.pbf|--cell-window-vertices|1000"
                    -DMODE=match -DOWN_LINES=1)
    # LOAMAP_SPLIT_LINES=0: every rank keeps every line, the windows from the node's counter.
    loamap_mpi_test(monaco_all_lines 2 "${osm}/monaco-latest.osm.pbf|--cell-window-vertices|500"
                    -DMODE=match -DSPLIT_LINES=0)
    loamap_mpi_test(monaco_terrain 3
                    "${osm}/monaco-latest.osm.pbf|--dem|${CMAKE_CURRENT_SOURCE_DIR}/data/dem/N43E007.hgt"
                    -DMODE=match)
    loamap_mpi_test(zurich_all 2
                    "${CMAKE_CURRENT_SOURCE_DIR}/data/cityjson/zurich_subset_lod2.json|--model-geometry|all"
                    -DMODE=match)
    loamap_mpi_test(helsinki_mesh 2 "${osm}/Helsinki.osm.pbf|--city-geometry|mesh|--threads|1"
                    -DMODE=match)
    # Delft's CityJSON (160 buildings) on 3 ranks; the 23k extract on 10, where rank 0 owns no
    # shard (rank0ShareOf) and only gathers, takes shared work and writes.
    loamap_mpi_test(delft 3 "${CMAKE_CURRENT_SOURCE_DIR}/data/cityjson/delft.json" -DMODE=match)
    loamap_mpi_test(monaco_osrm 10 "${osm}/monaco.osm.pbf|--threads|1" -DMODE=match
                    -DRANK0_OWNS_NONE=1)
    loamap_mpi_test(rejects_non_osm 2 "${CMAKE_CURRENT_SOURCE_DIR}/data/shaders/broken.frag"
                    -DMODE=fail "-DREGEX=broken.frag: cannot read as OSM")
    loamap_mpi_test(lost_rank 3 "${osm}/monaco-latest.osm.pbf" -DMODE=fail -DFAIL_RANK=1
                    "-DREGEX=rank 1: LOAMAP_MPI_FAIL_RANK")
endif()
