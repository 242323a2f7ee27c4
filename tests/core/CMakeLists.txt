swarm_add_test(core_tests
  SOURCES radio_memory_test.cc radio_faults_test.cc liveness_test.cc link_stats_test.cc identity_test.cc tick_bound_test.cc tick_watch_test.cc memory_link_test.cc gossip_addressing_test.cc sender_binding_test.cc run_partition_test.cc
  LIBS swarm::core)
