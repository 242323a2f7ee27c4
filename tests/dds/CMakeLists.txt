# The DDS edge. The bus, radio and inspector tests use a domain each; the
# wire codec tests (wire_*_test.cc) build samples by hand and need none.
swarm_add_test(dds_tests
  SOURCES
    dds_bus_test.cc
    dds_config_test.cc
    dds_radio_test.cc
    dds_inspect_test.cc
    network_flags_test.cc
    wire_frame_test.cc
    wire_motor_test.cc
    wire_report_test.cc
    wire_status_test.cc
    wire_lockstep_test.cc
    wire_stats_test.cc
    wire_gossip_test.cc
    wire_join_test.cc
    wire_view_test.cc
    security_grants_test.cc
  LIBS swarm::dds)
target_compile_definitions(dds_tests PRIVATE SWARM_LAUNCH_DIR="${PROJECT_SOURCE_DIR}/launch")
