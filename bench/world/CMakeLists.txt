# World step throughput (robot-ticks/s) and per-phase micro benchmarks.
swarm_add_bench(world_bench SOURCES world_bench.cc LIBS swarm::world)
