swarm_add_bench(robot_bench
  SOURCES robot_bench.cc
  LIBS swarm::robot)
