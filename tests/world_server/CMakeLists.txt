# world_server tests: geometry and sensors on hand-worked cases, motion and
# collisions, invariants over random runs, season statistics, determinism.
swarm_add_test(world_tests
  SOURCES
    geometry_test.cc
    grid_test.cc
    sensor_test.cc
    motion_test.cc
    property_test.cc
    season_test.cc
    determinism_test.cc
    def_test.cc
    world_node_test.cc
    lockstep_test.cc
    join_desk_test.cc
    world_lines_test.cc
    world_view_test.cc
  LIBS swarm::world
)
