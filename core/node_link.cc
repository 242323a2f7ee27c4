#include "core/node_link.h"

#include <algorithm>

namespace swarm {

void NodeLink::add(FrameHandler* h) {
  std::lock_guard<std::mutex> l(mu_);
  frames_.push_back(h);
}
void NodeLink::add(MotorHandler* h) {
  std::lock_guard<std::mutex> l(mu_);
  motors_.push_back(h);
}
void NodeLink::add(ReportHandler* h) {
  std::lock_guard<std::mutex> l(mu_);
  reports_.push_back(h);
}
void NodeLink::add(StatusHandler* h) {
  std::lock_guard<std::mutex> l(mu_);
  statuses_.push_back(h);
}
void NodeLink::remove(MotorHandler* h) {
  std::lock_guard<std::mutex> l(mu_);
  std::erase(motors_, h);
}
void NodeLink::clear_handlers() {
  std::lock_guard<std::mutex> l(mu_);
  frames_.clear();
  motors_.clear();
  reports_.clear();
  statuses_.clear();
}
void NodeLink::set_wake_when(std::function<bool()> f) {
  std::lock_guard<std::mutex> l(mu_);
  wake_when_ = std::move(f);
}

}  // namespace swarm
