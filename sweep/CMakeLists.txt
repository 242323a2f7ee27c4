# A grid of runs (namespace swarm::sweep): the plan and the runner that
# starts swarm_run processes and reads their run folders. It does not link
# the simulation.
add_library(swarm_sweep_lib STATIC
  sweep_plan.cc
  sweep_run.cc
)
add_library(swarm::sweep ALIAS swarm_sweep_lib)
target_link_libraries(swarm_sweep_lib PUBLIC swarm::monitor swarm::util)
