# The distributed swarm's protocol between processes, without DDS: the
# world's and the robots' sides of joining, and the processes themselves
# (world_server/world_process.h, robot_node/robot_process.h,
# monitor/monitor_process.h) over a MemoryNet, in virtual time: the
# scenarios of tests/multiprocess, in milliseconds.
swarm_add_test(protocol_tests SOURCES joining_test.cc processes_test.cc LIBS swarm::launch)
