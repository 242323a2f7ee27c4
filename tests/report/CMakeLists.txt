# The report tool's library: pure functions and reports over synthetic run
# folders (no simulation is linked).
swarm_add_test(report_tests
  SOURCES csv_table_test.cc statistics_test.cc report_test.cc lineage_test.cc spread_test.cc phylogeny_test.cc
  LIBS swarm::report)
# The phylogeny export on runs made here with the one-process runner.
swarm_add_test(report_run_tests
  SOURCES phylogeny_run_test.cc
  LIBS swarm::report swarm::launch)
