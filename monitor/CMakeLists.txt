# Swarm metrics, run outputs, reports. No DDS here; main.cpp (later) is the edge.
add_library(swarm_monitor STATIC
  swarm_metrics.cc
  run_outputs.cc
  monitor_node.cc
  summary.cc
)
add_library(swarm::monitor ALIAS swarm_monitor)
target_link_libraries(swarm_monitor PUBLIC swarm::common)
target_link_libraries(swarm_monitor PUBLIC swarm::proto)

# The monitor process of the distributed swarm (the DDS edge).
add_executable(monitor main.cpp)
target_link_libraries(monitor PRIVATE swarm::launch swarm::dds)
