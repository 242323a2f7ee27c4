swarm_add_test(dds_tests SOURCES dds_bus_test.cc dds_radio_test.cc LIBS swarm::dds)
