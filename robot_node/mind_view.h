#pragma once
// What only a robot knows, for watchers (core/arena_view.h): the evaluation
// under way, its genome's step sizes and lineage, the last fitness.

#include "core/arena_view.h"
#include "robot_node/robot.h"

namespace swarm::robot {

MindInView mind_of(const Robot& r);

}  // namespace swarm::robot
