# The arena drawn (namespace swarm::view): colours and their legends, the
# world-to-pixel transform, trails, what a robot's sensors see, the scene
# (the shapes of one view, for the page and the headless render alike),
# cairo's canvas, ffmpeg's mp4, the page and its server (civetweb), and
# swarm_view's commands. No DDS here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# Debian's civetweb-config.cmake names /usr/bin/civetweb, of another
# package (civetweb), and fails without it: the library is found directly.
find_path(CIVETWEB_INCLUDE_DIR civetweb.h REQUIRED)
find_library(CIVETWEB_LIBRARY civetweb REQUIRED)
find_package(nlohmann_json REQUIRED)

# The page (view/page/) built into the program: page_files.cc holds it.
set(page ${CMAKE_CURRENT_SOURCE_DIR}/page)
file(READ ${page}/index.html PAGE_INDEX)
file(READ ${page}/view.js PAGE_JS)
file(READ ${page}/view.css PAGE_CSS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${page}/index.html ${page}/view.js ${page}/view.css page_files.cc.in)
configure_file(page_files.cc.in ${CMAKE_CURRENT_BINARY_DIR}/page_files.cc @ONLY)
add_library(swarm_view_lib STATIC
  colour.cc
  transform.cc
  trails.cc
  sight.cc
  scene.cc
  canvas.cc
  video.cc
  render.cc
  behaviour.cc
  command.cc
  scales.cc
  series.cc
  timeline.cc
  playback.cc
  live.cc
  page_messages.cc
  viewer.cc
  recorded.cc
  web_server.cc
  serve.cc
  ${CMAKE_CURRENT_BINARY_DIR}/page_files.cc
)
add_library(swarm::view ALIAS swarm_view_lib)
target_link_libraries(swarm_view_lib PUBLIC swarm::monitor swarm::util
  PRIVATE PkgConfig::CAIRO ${CIVETWEB_LIBRARY} nlohmann_json::nlohmann_json)
target_include_directories(swarm_view_lib PRIVATE ${CIVETWEB_INCLUDE_DIR})
