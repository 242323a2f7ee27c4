swarm_add_bench(dds_bench
  SOURCES dds_bench.cc
  LIBS swarm::dds swarm::robot)
