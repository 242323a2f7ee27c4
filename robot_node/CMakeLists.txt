# A robot (namespace swarm::robot): controller, genome, evolution, newscast,
# the robot as a bus participant, its checkpoint, joining, and the robot_node
# process. No DDS here
# (docs/design.md, "Layout and dependency rules"); apps/robot_node.cpp adds the DDS edge.
add_library(swarm_robot STATIC
  robot_def.cc
  genome.cc
  controller.cc
  newscast.cc
  robot.cc
  robot_node.cc
  state_codec.cc
  joiner.cc
  robot_checkpoint.cc
  robot_process.cc
  robot_flags.cc
  mind_view.cc
)
add_library(swarm::robot ALIAS swarm_robot)
target_link_libraries(swarm_robot PUBLIC swarm::core swarm::util swarm::proto Eigen3::Eigen spdlog::spdlog)
