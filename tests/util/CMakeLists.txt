swarm_add_test(util_tests SOURCES output_file_test.cc text_test.cc file_io_test.cc id_claim_test.cc LIBS swarm::util)
