# The sweep: its plan, and a sweep over a fake runner (no simulation linked).
swarm_add_test(sweep_tests SOURCES sweep_test.cc LIBS swarm::sweep)
