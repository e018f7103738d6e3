# SPDX-License-Identifier: MIT
# The command-line tools: loamap-view (a scripted headless session, bad
# input, the install as an app sees it) and loamap-inspect --labels.
# add_failure_test(NAME REGEX ARGS...): the command (loamap-view ARGS) must fail with REGEX.
function(add_view_failure_test name regex)
    list(JOIN ARGN "|" joined)
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:loamap-view>|${joined}" "-DREGEX=${regex}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
    set_tests_properties(${name} PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack)
endfunction()
add_test(NAME view_headless_session
         COMMAND loamap-view ${sample_pack} --headless --hud
                 --script ${CMAKE_SOURCE_DIR}/examples/kiosk-session.script
                 --dump ${CMAKE_BINARY_DIR}/test-output/view-session
                 --stats ${CMAKE_BINARY_DIR}/test-output/view-session/stats.json)
set_tests_properties(view_headless_session PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                     FIXTURES_SETUP view_headless
                     PASS_REGULAR_EXPRESSION "\"frames\": [1-9][0-9]*, \"frame_ms_median\"")
# The same session in a window, its input as SDL events (SDL's offscreen driver: GLES on EGL
# without a display), then both runs' shots compared.
add_test(NAME view_window_session
         COMMAND loamap-view ${sample_pack} --hud --width 800 --height 600
                 --script ${CMAKE_SOURCE_DIR}/examples/kiosk-session.script
                 --dump ${CMAKE_BINARY_DIR}/test-output/view-window)
set_tests_properties(view_window_session PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                     FIXTURES_SETUP view_window ENVIRONMENT SDL_VIDEODRIVER=offscreen)
add_test(NAME view_window_matches_headless
         COMMAND ${CMAKE_COMMAND} -DA=${CMAKE_BINARY_DIR}/test-output/view-window
                 -DB=${CMAKE_BINARY_DIR}/test-output/view-session
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CompareShots.cmake)
set_tests_properties(view_window_matches_headless PROPERTIES LABELS gl
                     FIXTURES_REQUIRED "view_headless;view_window")
add_view_failure_test(view_rejects_unknown_script_command "bad.script:3: unknown command 'jump'"
                      ${sample_pack} --headless --script ${CMAKE_CURRENT_SOURCE_DIR}/data/view/bad.script)
add_view_failure_test(view_rejects_corrupt_pack "loamap-view: error: .*broken.frag: "
                      ${CMAKE_CURRENT_SOURCE_DIR}/data/shaders/broken.frag --headless
                      --script ${CMAKE_SOURCE_DIR}/examples/kiosk-session.script)
# No display server: the window cannot open, and the viewer says so (SDL's X11 driver without
# DISPLAY: the same on any machine).
add_view_failure_test(view_without_display_fails_clearly "cannot open a display" ${sample_pack})
set_tests_properties(view_without_display_fails_clearly PROPERTIES
                     ENVIRONMENT "SDL_VIDEODRIVER=x11;DISPLAY=;WAYLAND_DISPLAY=")

# The install as an app sees it (C example against the installed package, static C++ link,
# pkg-config, exports). Not in sanitizer or fuzz builds: an app built without the sanitizer
# runtime cannot link their instrumented libraries.
if(NOT LOAMAP_SANITIZE AND NOT LOAMAP_FUZZ)
    add_test(NAME install_and_embed
             COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${CMAKE_SOURCE_DIR}
                     -DWORK=${CMAKE_BINARY_DIR}/test-output/install -DPACK=${sample_pack}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/InstallAndEmbed.cmake)
    set_tests_properties(install_and_embed PROPERTIES LABELS gl FIXTURES_REQUIRED monaco_pack
                         RUN_SERIAL TRUE)
endif()

# loamap-inspect --labels: the label candidates of the sample pack, street names first.
add_test(NAME inspect_labels_monaco COMMAND loamap-inspect ${sample_pack} --labels)
set_tests_properties(inspect_labels_monaco PROPERTIES LABELS unit FIXTURES_REQUIRED monaco_pack
    PASS_REGULAR_EXPRESSION "\"text\": \"[^\"]+\", \"kind\": \"road\", \"rank\": [0-9]+, \"feature\": null, \"glyphs\": [1-9][0-9]*, \"points\": [2-9]")
add_test(NAME bench_label_placement_smoke COMMAND loamap-bench --label-placement 50)
set_tests_properties(bench_label_placement_smoke PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"label_candidates_on_screen_max\": [1-9][0-9]*, .*\"placement_ms_median\"")
