# The world (namespace swarm::world): arena, bodies, collisions, ray
# sensors, plants, seasons; the world as a bus participant, the lockstep,
# joining, and the world_server process. No DDS here (docs/design.md,
# "Layout and dependency rules"): core/'s interfaces and the protobuf schemas.
add_library(swarm_world STATIC
  world_def.cc
  world.cc
  world_state.cc
  placement.cc
  plants.cc
  grid.cc
  phase_motors.cc
  phase_move.cc
  phase_eat.cc
  phase_sense.cc
  world_node.cc
  lockstep.cc
  join_desk.cc
  world_lines.cc
  world_process.cc
  world_view.cc
)
add_library(swarm::world ALIAS swarm_world)
target_include_directories(swarm_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_world PUBLIC swarm::core swarm::util swarm::proto)

