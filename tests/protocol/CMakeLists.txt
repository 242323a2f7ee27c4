# The distributed swarm's protocol between processes, without DDS: the
# world's and the robots' sides of joining, and the processes' loops over
# the in-memory node link.
swarm_add_test(protocol_tests SOURCES joining_test.cc LIBS swarm::world swarm::robot)
