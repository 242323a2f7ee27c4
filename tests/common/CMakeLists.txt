swarm_add_test(common_tests
  SOURCES radio_memory_test.cc radio_faults_test.cc output_file_test.cc text_test.cc file_io_test.cc liveness_test.cc link_stats_test.cc identity_test.cc tick_bound_test.cc
  LIBS swarm::common)
