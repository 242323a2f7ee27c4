#pragma once
// Joining the distributed swarm, the robot's side (the world's is
// world_server/join_desk.h). Two stages, each asked again every
// `resend_seconds` until the world answers (a sample can be lost before
// discovery settles): claim an id (ready = false), then, once the radio and
// the lockstep endpoints are matched, say ready and be counted in. A robot
// started with an id claims that one; otherwise it takes the id granted.
// Pure logic: the caller sends the asks and feeds in the answers.

#include <cstdint>
#include <optional>
#include <string>

#include "core/messages.h"

namespace swarm::robot {

class Joiner {
 public:
  static constexpr uint32_t kAnyId = kAnyRobotId;

  struct Ask {
    uint64_t nonce;
    uint32_t id;
    bool ready;
  };

  // `id` = kAnyId asks the world for a free one.
  Joiner(uint64_t nonce, uint32_t id, double resend_seconds = 0.5);

  // The ask to send at time `now` (seconds, any steady clock) for the stage
  // `ready`, if one is due; none once that stage is answered or refused.
  std::optional<Ask> due(bool ready, double now);
  // An answer from the world; answers to other nonces are ignored.
  void on_reply(uint64_t nonce, uint32_t id, bool ready);

  bool answered(bool ready) const { return answered_[ready ? 1 : 0]; }
  // The world refused: the id asked for is held by another robot process,
  // or (asking for any) none is free. Says which, for the person.
  bool refused() const { return refused_; }
  std::string why_refused() const;
  // The id asked for or granted (kAnyId before a grant).
  uint32_t id() const { return id_; }

 private:
  uint64_t nonce_;
  uint32_t id_;
  bool asked_for_any_;
  double resend_;
  bool answered_[2] = {false, false};
  bool refused_ = false;
  std::optional<double> last_ask_[2];
};

}  // namespace swarm::robot
