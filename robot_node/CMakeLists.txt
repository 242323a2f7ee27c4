# A robot's mind: controller, genome, evolution, newscast. No DDS here
# (DESIGN.md §2); apps/robot_node.cpp adds the DDS edge.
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
)
add_library(swarm::robot ALIAS swarm_robot)
target_link_libraries(swarm_robot PUBLIC swarm::core swarm::util swarm::proto Eigen3::Eigen spdlog::spdlog)
