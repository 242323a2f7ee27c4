swarm_add_bench(swarm_bench SOURCES swarm_bench.cc LIBS swarm::launch)
