# Starting a swarm: the one-process runner (library + thin main), the sweep
# and report tools, scenario files for the paper's grid.
execute_process(COMMAND git rev-parse --short HEAD
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE SWARM_GIT_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SWARM_GIT_REVISION)
  set(SWARM_GIT_REVISION unknown)
endif()

add_library(swarm_launch STATIC
  experiment.cc
  one_process.cc
  run_loop.cc
)
add_library(swarm::launch ALIAS swarm_launch)
target_link_libraries(swarm_launch PUBLIC swarm::world swarm::robot swarm::monitor swarm::common)
target_compile_definitions(swarm_launch PRIVATE SWARM_GIT_REVISION="${SWARM_GIT_REVISION}")

add_executable(swarm_run swarm_run.cpp)
target_link_libraries(swarm_run PRIVATE swarm::launch)

# The sweep and report tools read and write run folders only; they do not
# link the simulation.
add_library(swarm_tools STATIC
  sweep.cc
  ../monitor/report.cc
  ../monitor/lineage.cc
)
add_library(swarm::tools ALIAS swarm_tools)
target_link_libraries(swarm_tools PUBLIC swarm::monitor swarm::common)

add_executable(swarm_sweep swarm_sweep.cpp)
target_link_libraries(swarm_sweep PRIVATE swarm::tools)
add_executable(swarm_report swarm_report.cpp)
target_link_libraries(swarm_report PRIVATE swarm::tools)

