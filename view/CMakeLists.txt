# The arena drawn (namespace swarm::view): colours and their legends, the
# world-to-pixel transform, trails, what a robot's sensors see, the scene
# (the shapes of one view, for the page and the headless render alike),
# cairo's canvas, ffmpeg's mp4, and swarm_view's commands. No DDS here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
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
)
add_library(swarm::view ALIAS swarm_view_lib)
target_link_libraries(swarm_view_lib PUBLIC swarm::monitor swarm::util PRIVATE PkgConfig::CAIRO)
