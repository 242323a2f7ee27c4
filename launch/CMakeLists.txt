# The one-process swarm (namespace swarm::launch): every role on an
# InMemoryBus and InMemoryRadio, and the run loop around it (progress,
# checkpoints, stop and resume, summary.json). Also here: scenario files,
# the launch script of the distributed swarm, Cyclone configurations.
add_library(swarm_launch STATIC
  one_process.cc
  run_loop.cc
)
add_library(swarm::launch ALIAS swarm_launch)
target_link_libraries(swarm_launch PUBLIC swarm::experiment swarm::world swarm::robot swarm::monitor swarm::core swarm::util)
