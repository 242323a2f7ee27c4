swarm_add_test(launch_tests
  SOURCES one_process_test.cc crash_test.cc run_loop_test.cc loss_bound_test.cc
  LIBS swarm::launch)
target_compile_definitions(launch_tests PRIVATE SWARM_SCENARIOS="${PROJECT_SOURCE_DIR}/launch/scenarios")
