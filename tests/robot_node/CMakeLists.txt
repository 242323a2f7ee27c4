swarm_add_test(robot_tests
  SOURCES
    def_test.cc
    genome_test.cc
    controller_test.cc
    evolution_test.cc
    newscast_test.cc
    newscast_validation_test.cc
    snapshot_test.cc
    joiner_test.cc
    world_watch_test.cc
    robot_node_test.cc
    robot_checkpoint_test.cc
    state_codec_test.cc
  LIBS swarm::robot GTest::gmock)
