#include "core/memory_link.h"

#include <algorithm>
#include <cstdio>
#include <exception>

namespace swarm {

// Lock order: a link's (or Sleeper's) mutex before the net's, never the
// other way: the delivery thread takes a link's mutex only with the net's
// released, and actors take the net's inside their own.

MemoryNet::MemoryNet(int64_t latency_ns) : latency_ns_(latency_ns), thread_([this] { schedule(); }) {}

MemoryNet::~MemoryNet() {
  {
    std::lock_guard<std::mutex> g(mu_);
    stopping_ = true;
    cv_.notify_all();
  }
  thread_.join();
}

double MemoryNet::now_s() const {
  std::lock_guard<std::mutex> g(mu_);
  return static_cast<double>(now_ns_) / 1e9;
}

size_t MemoryNet::add_actor(std::mutex* mu, std::condition_variable* a, std::condition_variable* b) {
  std::lock_guard<std::mutex> g(mu_);
  Actor& actor = actors_.emplace_back();
  actor.mu = mu;
  actor.cv[0] = a;
  actor.cv[1] = b;
  return actors_.size() - 1;
}

void MemoryNet::remove_actor(size_t a) {
  std::unique_lock<std::mutex> g(mu_);
  // The delivery thread may be about to wake it (advance()'s list).
  cv_.wait(g, [&] { return !waking_; });
  actors_[a].state = Actor::State::kGone;
  cv_.notify_all();
}

template <class Done>
bool MemoryNet::block(size_t a, Actor::State s, std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                      int64_t timeout_ns, Done done) {
  int64_t deadline = 0;
  {
    std::lock_guard<std::mutex> g(mu_);
    deadline = timeout_ns > INT64_MAX - now_ns_ ? INT64_MAX : now_ns_ + timeout_ns;
  }
  for (;;) {
    if (done()) return true;
    {
      std::lock_guard<std::mutex> g(mu_);
      Actor& actor = actors_[a];
      if (now_ns_ >= deadline || actor.state == Actor::State::kGone) {
        if (actor.state != Actor::State::kGone) actor.state = Actor::State::kRunning;
        return false;
      }
      actor.state = s;
      actor.deadline_ns = deadline;
      cv_.notify_all();  // the delivery thread may now move the time on
    }
    cv.wait(lock);
    std::lock_guard<std::mutex> g(mu_);
    if (actors_[a].state != Actor::State::kGone) actors_[a].state = Actor::State::kRunning;
  }
}

void MemoryNet::send(MemoryLink* from, Role to, const Sample& s) {
  for (MemoryLink* l : links_) {
    if (l != from && l->role_ == to) queue_.push_back({l, now_ns_ + latency_ns_, s});
  }
  cv_.notify_all();
}

std::vector<MemoryNet::Actor*> MemoryNet::advance() {
  int64_t earliest = queue_.empty() ? INT64_MAX : queue_.front().due_ns;
  for (const Actor& a : actors_) {
    if (a.state == Actor::State::kRunning) return {};
    if (a.state != Actor::State::kGone) earliest = std::min(earliest, a.deadline_ns);
  }
  if (earliest == INT64_MAX) return {};
  now_ns_ = std::max(now_ns_, earliest);
  std::vector<Actor*> woken;
  for (Actor& a : actors_) {
    if (a.state != Actor::State::kGone && a.deadline_ns <= now_ns_) {
      a.state = Actor::State::kRunning;
      woken.push_back(&a);
    }
  }
  return woken;
}

void MemoryNet::schedule() {
  std::unique_lock<std::mutex> g(mu_);
  while (!stopping_) {
    if (!queue_.empty() && queue_.front().due_ns <= now_ns_) {
      Delivery d = std::move(queue_.front());
      queue_.pop_front();
      delivering_ = d.to;
      g.unlock();
      try {
        deliver(d);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "MemoryNet: a handler threw: %s\n", e.what());
      }
      g.lock();
      delivering_ = nullptr;
      cv_.notify_all();  // a close() may wait for it
      continue;
    }
    const int64_t before = now_ns_;
    const std::vector<Actor*> woken = advance();
    if (now_ns_ != before && woken.empty()) continue;  // a delivery is due now
    if (!woken.empty()) {
      waking_ = true;
      g.unlock();
      for (Actor* a : woken) {
        std::lock_guard<std::mutex> l(*a->mu);
        for (auto* cv : a->cv) {
          if (cv) cv->notify_all();
        }
      }
      g.lock();
      waking_ = false;
      cv_.notify_all();
      continue;
    }
    cv_.wait(g);
  }
}

void MemoryNet::deliver(Delivery& d) {
  MemoryLink* to = d.to;
  std::unique_lock<std::mutex> l(to->mu_);
  const auto wake_if = [&](Actor::State waiting_in) {
    std::lock_guard<std::mutex> g(mu_);
    Actor& a = actors_[to->actor_];
    if (a.state == waiting_in) a.state = Actor::State::kRunning;
  };
  {
    std::lock_guard<std::mutex> g(mu_);
    if (!to->open_) return;
  }
  if (const auto* f = std::get_if<Frame>(&d.sample)) {
    to->dispatch(*f);
  } else if (const auto* m = std::get_if<MotorCommand>(&d.sample)) {
    to->dispatch(*m);
  } else {
    to->inbox_.push_back(std::move(d.sample));
    wake_if(Actor::State::kPolling);
    to->poll_cv_.notify_all();
    return;
  }
  // As a DDS listener's dispatch: wakes wait_until() when the link says so.
  if (to->wakes()) {
    wake_if(Actor::State::kWaiting);
    to->cv_.notify_all();
  }
}

MemoryNet::Sleeper::Sleeper(MemoryNet& net) : net_(net), actor_(net.add_actor(&mu_, &cv_, nullptr)) {}

MemoryNet::Sleeper::~Sleeper() { net_.remove_actor(actor_); }

void MemoryNet::Sleeper::sleep_for(double seconds) {
  std::unique_lock<std::mutex> lock(mu_);
  net_.block(actor_, Actor::State::kSleeping, lock, cv_, static_cast<int64_t>(seconds * 1e9), [] { return false; });
}

MemoryLink::MemoryLink(MemoryNet& net, Role role, uint32_t robots)
    : net_(net), role_(role), robots_(robots), actor_(net.add_actor(&mu_, &cv_, &poll_cv_)) {
  std::lock_guard<std::mutex> g(net_.mu_);
  net_.links_.push_back(this);
  // Transient-local reports: a monitor that joins late is sent what the
  // robots alive still hold.
  if (role_ == Role::kMonitor) {
    for (MemoryLink* l : net_.links_) {
      for (const auto& r : l->history_) net_.queue_.push_back({this, net_.now_ns_ + net_.latency_ns_, r});
    }
  }
  net_.cv_.notify_all();
}

MemoryLink::~MemoryLink() { close(); }

void MemoryLink::close() {
  {
    std::unique_lock<std::mutex> g(net_.mu_);
    open_ = false;
    std::erase(net_.links_, this);
    std::erase_if(net_.queue_, [this](const MemoryNet::Delivery& d) { return d.to == this; });
    net_.cv_.wait(g, [&] { return net_.delivering_ != this; });
    history_.clear();
  }
  net_.remove_actor(actor_);
}

void MemoryLink::sever() {
  std::lock_guard<std::mutex> g(net_.mu_);
  severed_ = true;
  open_ = false;
  std::erase(net_.links_, this);
  std::erase_if(net_.queue_, [this](const MemoryNet::Delivery& d) { return d.to == this; });
  history_.clear();
  // Its thread, wherever it waits, wakes to throw; the time no longer
  // waits for it.
  net_.actors_[actor_].state = MemoryNet::Actor::State::kGone;
  cv_.notify_all();
  poll_cv_.notify_all();
  net_.cv_.notify_all();
}

bool MemoryLink::severed() const {
  std::lock_guard<std::mutex> g(net_.mu_);
  return severed_;
}

void MemoryLink::publish(const Frame& f) {
  std::lock_guard<std::mutex> g(net_.mu_);
  if (open_) net_.send(this, Role::kRobot, f);
}

void MemoryLink::publish(const MotorCommand& m) {
  std::lock_guard<std::mutex> g(net_.mu_);
  if (open_) net_.send(this, Role::kWorld, m);
}

void MemoryLink::publish(const EvaluationReport& r) {
  std::lock_guard<std::mutex> g(net_.mu_);
  if (!open_) return;
  history_.push_back(r);
  if (history_.size() > kReportHistory) history_.pop_front();
  net_.send(this, Role::kMonitor, r);
}

void MemoryLink::publish(const WorldStatus& s) {
  std::lock_guard<std::mutex> g(net_.mu_);
  if (!open_) return;
  net_.send(this, Role::kMonitor, s);
  if (s.finished) net_.send(this, Role::kRobot, s);  // swarm_control
}

void MemoryLink::publish_join(uint64_t nonce, uint32_t robot_id, bool ready) {
  std::lock_guard<std::mutex> g(net_.mu_);
  if (open_) net_.send(this, Role::kWorld, MemoryNet::Join{nonce, robot_id, ready});
}

void MemoryLink::publish_join_reply(uint64_t nonce, uint32_t robot_id, bool ready) {
  std::lock_guard<std::mutex> g(net_.mu_);
  if (open_) net_.send(this, Role::kRobot, MemoryNet::JoinReply{nonce, robot_id, ready});
}

void MemoryLink::publish(const RobotStats& s) {
  std::lock_guard<std::mutex> g(net_.mu_);
  if (open_) net_.send(this, Role::kMonitor, s);
}

void MemoryLink::publish(const LockstepWindow&) {}  // for watchers; no process reads it
void MemoryLink::publish(const ArenaView&) {}       // likewise

int MemoryLink::poll(int64_t timeout_ns) {
  std::unique_lock<std::mutex> lock(mu_);
  if (timeout_ns > 0) {
    net_.block(actor_, MemoryNet::Actor::State::kPolling, lock, poll_cv_, timeout_ns,
               [&] { return !inbox_.empty() || severed(); });
  }
  int n = 0;
  while (!inbox_.empty()) {
    if (severed()) throw LinkSevered{};
    MemoryNet::Sample s = std::move(inbox_.front());
    inbox_.pop_front();
    ++n;
    if (const auto* r = std::get_if<EvaluationReport>(&s)) {
      dispatch(*r);
    } else if (const auto* st = std::get_if<WorldStatus>(&s)) {
      dispatch(*st);
    } else if (const auto* j = std::get_if<MemoryNet::Join>(&s)) {
      if (j->id != kAnyId && j->id >= robots_) continue;  // as the DDS bus drops it
      if (on_join) on_join(j->nonce, j->id, j->ready);
    } else if (const auto* jr = std::get_if<MemoryNet::JoinReply>(&s)) {
      if (on_join_reply) on_join_reply(jr->nonce, jr->id, jr->ready);
    } else if (const auto* rs = std::get_if<RobotStats>(&s)) {
      if (on_robot_stats) on_robot_stats(*rs);
    }
  }
  if (severed()) throw LinkSevered{};
  return n;
}

bool MemoryLink::wait_until(std::unique_lock<std::mutex>& lock, const std::function<bool()>& done,
                            int64_t timeout_ns) {
  const bool ok = net_.block(actor_, MemoryNet::Actor::State::kWaiting, lock, cv_, timeout_ns,
                             [&] { return done() || severed(); });
  if (severed()) throw LinkSevered{};
  return ok;
}

uint32_t MemoryLink::lockstep_matched() const {
  std::lock_guard<std::mutex> g(net_.mu_);
  const Role peer = role_ == Role::kWorld ? Role::kRobot : role_ == Role::kRobot ? Role::kWorld : role_;
  if (peer == role_) return 0;
  uint32_t n = 0;
  for (const MemoryLink* l : net_.links_) n += l->role_ == peer ? 1 : 0;
  return n;
}

}  // namespace swarm
