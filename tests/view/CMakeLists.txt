# The arena drawn: the pure parts (transform, colours, trails, sight, scene),
# cairo's canvas by its pixels, and render on a view file written here.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
swarm_add_test(view_tests
  SOURCES transform_test.cc colour_test.cc trails_test.cc sight_test.cc scene_test.cc canvas_test.cc render_test.cc behaviour_test.cc
  LIBS swarm::view PkgConfig::CAIRO)
