# The arena drawn: the pure parts (transform, colours, trails, sight, scene),
# cairo's canvas by its pixels, and render on a view file written here.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(nlohmann_json REQUIRED)
swarm_add_test(view_tests
  SOURCES transform_test.cc colour_test.cc trails_test.cc sight_test.cc scene_test.cc canvas_test.cc render_test.cc behaviour_test.cc
  LIBS swarm::view PkgConfig::CAIRO)
# The page's server without a browser: protocol, replay and live sessions,
# the series, and civetweb on loopback (its own client speaks WebSocket).
swarm_add_test(view_serve_tests
  SOURCES series_test.cc timeline_test.cc playback_test.cc page_messages_test.cc viewer_test.cc recorded_test.cc
          web_server_test.cc
  LIBS swarm::view nlohmann_json::nlohmann_json ${CIVETWEB_LIBRARY})
target_include_directories(view_serve_tests PRIVATE ${CIVETWEB_INCLUDE_DIR})

# The page in Debian's chromium (tests/view/browser/browser_test.sh), each
# on a DDS domain of its own; skipped (77) where chromium or node is absent.
function(swarm_browser_test name scenario domain)
  add_test(NAME Browser.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/browser_test.sh ${PROJECT_BINARY_DIR} ${domain}
                   ${PROJECT_SOURCE_DIR} ${scenario})
  set_tests_properties(Browser.${name} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endfunction()
swarm_browser_test(AReplayPlaysPausesStepsAndScrubsSmoothly replay 152)
swarm_browser_test(BadInputsAreSaidOnThePageAndInTheTerminal inputs 154)
swarm_browser_test(ALiveSwarmIsDrawnWhereTheWorldPutsIt live 156)
