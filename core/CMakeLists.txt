# The swarm's shared vocabulary (namespace swarm): messages, the bus and the
# radio with their in-memory and fault-injecting versions, the body, seasons,
# the RNG, link counts, identities, the crash plan. No DDS, no files.
add_library(swarm_core STATIC
  body_def.cc
  crash_plan.cc
  gossip_addressing.cc
  node_link.cc
  tick_watch.cc
  identity.cc
  link_stats.cc
  memory_link.cc
  radio_faults.cc
  radio_memory.cc
  run_partition.cc
  sender_binding.cc
)
add_library(swarm::core ALIAS swarm_core)
target_link_libraries(swarm_core PUBLIC Threads::Threads)
target_include_directories(swarm_core PUBLIC ${PROJECT_SOURCE_DIR})
