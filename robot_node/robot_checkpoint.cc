#include "robot_node/robot_checkpoint.h"

#include <filesystem>
#include <system_error>

#include "checkpoint.pb.h"
#include "util/file_io.h"
#include "robot_node/state_codec.h"

namespace swarm::robot {

namespace fs = std::filesystem;

RobotCheckpoint::RobotCheckpoint(std::string dir, uint32_t id, uint64_t every)
    : dir_(std::move(dir)),
      name_("robot-" + std::to_string(id) + ".pb"),
      path_((fs::path(dir_) / name_).string()),
      every_(every) {}

std::string RobotCheckpoint::resume(Robot* robot, RobotNode* node, bool* resumed) {
  *resumed = false;
  std::error_code ec;
  if (!fs::exists(path_, ec)) return "";
  std::string bytes;
  proto::RobotNodeCheckpoint cp;
  if (auto why = util::read_checked_file(path_, &bytes); !why.empty()) return why;
  if (!cp.ParseFromString(bytes)) return path_ + ": not a robot checkpoint";
  if (auto why = robot->restore(cp.robot()); !why.empty()) return path_ + ": " + why;
  published_ = cp.evaluations_published();
  if (cp.with_last_report()) node->set_last_report(load_report(cp.last_report()));
  *resumed = true;
  return "";
}

std::string RobotCheckpoint::on_report(const Robot& robot, const EvaluationReport& r) {
  ++published_;
  if (published_ % every_ != 0) return "";
  return save(robot, r);
}

std::string RobotCheckpoint::save(const Robot& robot,
                                  const std::optional<EvaluationReport>& last) const {
  proto::RobotNodeCheckpoint cp;
  robot.save(cp.mutable_robot());
  cp.set_evaluations_published(published_);
  if (last) {
    cp.set_with_last_report(true);
    save_report(*last, cp.mutable_last_report());
  }
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return dir_ + ": cannot create: " + ec.message();
  std::string bytes;
  cp.SerializeToString(&bytes);
  return util::write_checked_file_atomically(dir_, name_, bytes);
}

}  // namespace swarm::robot
