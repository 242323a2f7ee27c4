swarm_add_test(config_tests SOURCES config_test.cc LIBS swarm::common)
