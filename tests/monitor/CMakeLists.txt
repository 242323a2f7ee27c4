swarm_add_test(monitor_tests
  SOURCES swarm_metrics_test.cc run_outputs_test.cc monitor_node_test.cc run_folder_test.cc overlay_test.cc link_watch_test.cc monitor_lines_test.cc view_file_test.cc
  LIBS swarm::monitor)
