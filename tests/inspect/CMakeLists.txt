swarm_add_test(inspect_tests
  SOURCES sample_json_test.cc sample_json_fields_test.cc topic_rates_test.cc endpoint_check_test.cc recording_test.cc spread_watch_test.cc views_test.cc print_test.cc command_test.cc
          replay_test.cc watch_test.cc overlay_file_test.cc
  LIBS swarm::inspect)
