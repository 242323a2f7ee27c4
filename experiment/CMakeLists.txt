# An experiment (namespace swarm::experiment): the file (idl/experiment.proto)
# read with file:line errors, its Setup of Def structs for the world, the
# robots, the radio and the monitor, and the run's summary. What every
# program needs; the one-process runner (launch/) does not own it.
# A tree without .git (a container build's context) names its revision with
# -DSWARM_GIT_REVISION=...
if(NOT SWARM_GIT_REVISION)
  execute_process(COMMAND git rev-parse --short HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE SWARM_GIT_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT SWARM_GIT_REVISION)
  set(SWARM_GIT_REVISION unknown)
endif()
add_library(swarm_experiment STATIC
  config.cc
  experiment.cc
  overrides.cc
  run_summary.cc
  process_defs.cc
)
add_library(swarm::experiment ALIAS swarm_experiment)
target_link_libraries(swarm_experiment PUBLIC swarm::world swarm::robot swarm::monitor swarm::core swarm::util swarm::proto)
target_compile_definitions(swarm_experiment PRIVATE SWARM_GIT_REVISION="${SWARM_GIT_REVISION}")
