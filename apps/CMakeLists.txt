# The programs: each main parses flags, builds the node, runs, reports. All of
# them land in build/bin/. Nothing includes this folder.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The one-process tools: no Cyclone here.
add_executable(swarm_run swarm_run.cpp)
target_link_libraries(swarm_run PRIVATE swarm::launch)
add_executable(swarm_sweep swarm_sweep.cpp)
target_link_libraries(swarm_sweep PRIVATE swarm::sweep)
add_executable(swarm_report swarm_report.cpp)
target_link_libraries(swarm_report PRIVATE swarm::report)

# The distributed swarm's processes: the DDS edge around the same libraries.
add_executable(world_server world_server.cpp)
target_link_libraries(world_server PRIVATE swarm::experiment swarm::dds)
add_executable(robot_node robot_node.cpp)
target_link_libraries(robot_node PRIVATE swarm::experiment swarm::dds)
add_executable(monitor monitor.cpp)
target_link_libraries(monitor PRIVATE swarm::experiment swarm::dds)
add_executable(swarm_inspect swarm_inspect.cpp)
target_link_libraries(swarm_inspect PRIVATE swarm::inspect swarm::dds)
