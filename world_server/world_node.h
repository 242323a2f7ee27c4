#pragma once
// The world as a bus participant (docs/design.md, "The lockstep"): publish
// Frame(t), collect Motor(t) from every present robot, step to t+1, publish
// WorldStatus(t). How long to wait for motors is the transport's business:
// in one process every answer is in before publish() returns; over DDS the
// world server waits on a deadline and then calls finish_tick() regardless.
// A robot that misses the deadline is marked absent and its body stands
// still; any valid Motor from it later marks it present again (one for a
// past tick counts as late: the robot is waited for from the next frame).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/bus.h"
#include "world_server/world.h"

namespace swarm::world {

// Why a Motor sample was dropped; counted, so a person can see it happen.
enum class MotorReject : int { kUnknownRobot = 0, kWrongTick, kNotFinite, kDuplicate, kCount };
const char* to_string(MotorReject r);

class WorldNode : public MotorHandler {
 public:
  // `all_present`: every robot counts as present from the start (one
  // process); otherwise robots become present by answering.
  WorldNode(World* world, Bus* bus, bool all_present);

  void publish_frame();
  void on_motor(const MotorCommand& m) override;
  // Every present robot has answered Frame(t).
  bool all_answered() const { return answered_present_ == present_count_; }
  uint32_t answered() const { return answered_count_; }
  // Applies the motors (silent robots stand still and become absent), steps,
  // publishes WorldStatus(t).
  void finish_tick();
  // How the transport's wait for this tick went, for the next status: frame
  // out to last motor in, whose motor that was, deadlines missed so far.
  void set_lockstep_timing(uint64_t latency_us, uint32_t slowest, uint64_t deadlines_missed) {
    timing_ = {latency_us, slowest, deadlines_missed};
  }
  // Called with every status just published (the world server sums them
  // into its swarm_lockstep windows).
  std::function<void(const WorldStatus&)> after_status;
  // The last status, `finished` set, for the last tick stepped: it tells the
  // robots and the monitor that the run is over.
  void publish_final_status();

  void set_present(uint32_t robot, bool present);
  bool present(uint32_t robot) const { return present_[robot] != 0; }
  uint32_t present_count() const { return present_count_; }
  uint64_t rejected(MotorReject r) const { return rejected_[static_cast<int>(r)]; }
  const World& world() const { return *world_; }
  const Frame& frame() const { return frame_; }
  uint64_t reports_total() const { return reports_total_; }
  // Motors that came after their tick's deadline from a robot then absent.
  uint64_t late() const { return late_; }
  // Motors dropped, for every reason.
  uint64_t rejected_total() const;

 private:
  WorldStatus status(uint64_t tick) const;

  World* world_;
  Bus* bus_;
  Frame frame_;
  std::vector<Motor> motors_;
  std::vector<uint8_t> present_;
  std::vector<uint8_t> answered_;
  uint32_t present_count_ = 0;
  uint32_t answered_count_ = 0;
  uint32_t answered_present_ = 0;
  uint64_t reports_total_ = 0;
  uint64_t late_ = 0;
  struct Timing {
    uint64_t latency_us = 0;
    uint32_t slowest = WorldStatus::kNoRobot;
    uint64_t deadlines_missed = 0;
  } timing_;
  uint64_t rejected_[static_cast<int>(MotorReject::kCount)] = {};
};

}  // namespace swarm::world
