# The programs: each main parses flags, builds the process, runs it, exits
# with its status. All of them land in build/bin/. Nothing includes this
# folder. Each link writes a map (build/apps/<program>.map) of what it took
# from each library: tests/layout checks that every library on a program's
# link line gives it something.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
function(swarm_program name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE "LINKER:-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map")
endfunction()

# The one-process tools: no Cyclone here.
swarm_program(swarm_run swarm::launch)
swarm_program(swarm_sweep swarm::sweep)
swarm_program(swarm_report swarm::report)
# The distributed swarm's processes: the DDS edge around the same libraries.
swarm_program(world_server swarm::experiment swarm::dds)
swarm_program(robot_node swarm::experiment swarm::dds)
swarm_program(monitor swarm::experiment swarm::dds)
swarm_program(swarm_inspect swarm::inspect swarm::dds)
if(TARGET swarm::view)
  swarm_program(swarm_view swarm::view swarm::inspect swarm::dds)
endif()
