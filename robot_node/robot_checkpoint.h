#pragma once
// The robot process's checkpoint, <dir>/robot-<id>.pb
// (proto::RobotNodeCheckpoint): the robot's whole state, how many evaluation
// reports it has published, and the last one. It is saved at every K-th
// evaluation end before that report leaves (so no report is ever published
// for a state that was not saved) and when the process stops. A robot
// started again with its id resumes from it and publishes the last report
// again, in case it died before the report left (the monitor drops
// duplicates).

#include <cstdint>
#include <optional>
#include <string>

#include "core/messages.h"
#include "robot_node/robot.h"
#include "robot_node/robot_node.h"

namespace swarm::robot {

class RobotCheckpoint {
 public:
  // REQUIRES: every >= 1.
  RobotCheckpoint(std::string dir, uint32_t id, uint64_t every);

  const std::string& path() const { return path_; }
  uint64_t published() const { return published_; }

  // If the file exists: restores `robot` and `node`'s last report from it
  // and sets *resumed. "" on success or when there is no file; else why the
  // file cannot be used, naming it (a robot must not silently start over in
  // a run it was part of).
  std::string resume(Robot* robot, RobotNode* node, bool* resumed);

  // For RobotNode::before_report: counts the report and saves at every
  // K-th. "" or why the save failed.
  std::string on_report(const Robot& robot, const EvaluationReport& r);

  // Saves now (creating the folder). "" or what failed.
  std::string save(const Robot& robot, const std::optional<EvaluationReport>& last) const;

 private:
  std::string dir_, name_, path_;
  uint64_t every_;
  uint64_t published_ = 0;
};

}  // namespace swarm::robot
