swarm_add_test(dds_tests SOURCES dds_bus_test.cc dds_radio_test.cc dds_inspect_test.cc network_flags_test.cc LIBS swarm::dds)
target_compile_definitions(dds_tests PRIVATE SWARM_LAUNCH_DIR="${PROJECT_SOURCE_DIR}/launch")
