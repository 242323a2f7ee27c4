swarm_add_test(experiment_tests
  SOURCES config_test.cc bad_config_test.cc
  LIBS swarm::experiment)
target_compile_definitions(experiment_tests PRIVATE
  SWARM_BAD_CONFIGS="${CMAKE_CURRENT_SOURCE_DIR}/bad_configs"
  SWARM_SCENARIOS="${PROJECT_SOURCE_DIR}/launch/scenarios")
