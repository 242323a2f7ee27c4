#include "monitor/monitor_node.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <spdlog/spdlog.h>

#include "util/text.h"

namespace swarm::monitor {

MonitorNode::MonitorNode(uint32_t robots, const MetricsDef& def, std::vector<SeasonPhase> phases,
                         RunOutputs* out)
    : metrics_(robots, def, std::move(phases)), out_(out), next_tick_(robots, 0), released_next_(robots, 0) {}

void MonitorNode::on_report(const EvaluationReport& r) {
  if (r.robot_id >= next_tick_.size()) {
    ++counters_.unknown_robot;
    return;
  }
  if (run_ticks_ != 0 && r.tick >= run_ticks_) {
    ++counters_.beyond_run;  // else it would hold back the robot's real reports as "copies"
    return;
  }
  if (now_s_ && !bound_) {
    if (held_.size() >= kHeldPerRobot * next_tick_.size()) {
      if (counters_.held_over++ == 0) {
        spdlog::warn("more than {} reports before the world's first status: dropped (and any more)", held_.size());
      }
      return;
    }
    held_.push_back(r);
    return;
  }
  if (bound_ && !bound_->accept(r.tick, now_s_())) {
    if (counters_.reports_ahead++ == 0) {
      spdlog::warn("a report of robot {} at tick {}, further than the swarm can be: dropped (and any more)",
                   r.robot_id, r.tick);
    }
    return;
  }
  const auto refused = [&](const std::string& why) {
    if (why.empty()) return false;
    if (counters_.implausible++ == 0) {
      spdlog::warn("a report of robot {} at tick {}: {}: dropped (and any more such)", r.robot_id, r.tick, why);
    }
    return true;
  };
  // What no honest evaluation gives is forged, whatever its tick (else a
  // forged report of an old tick would pass for a copy).
  if (limits_ && refused(implausible_report(r, *limits_, UINT64_MAX))) return;
  // A robot's report ticks strictly increase; anything else is a copy.
  if (r.tick < next_tick_[r.robot_id]) {
    ++counters_.duplicates;
    return;
  }
  // And an evaluation lasts tau ticks after the robot's previous one.
  if (limits_ && next_tick_[r.robot_id] != 0 &&
      refused(implausible_report(r, *limits_, next_tick_[r.robot_id] - 1))) {
    return;
  }
  next_tick_[r.robot_id] = r.tick + 1;
  ++counters_.reports;
  if (any_taken_ && r.tick <= taken_tick_) {
    // Its tick was already taken (a forced status): apply it now, late.
    ++counters_.late;
    pending_.push_back(r);
    release_reports_up_to(taken_tick_);
    write_new_samples();
    return;
  }
  pending_.push_back(r);
  drain();
}

void MonitorNode::on_status(const WorldStatus& s) {
  if (run_ticks_ != 0 && s.tick >= run_ticks_) {
    ++counters_.beyond_run;  // else rows would be written to its tick
    return;
  }
  if (now_s_ && !bound_) anchor(s.tick);
  if (bound_ && !bound_->accept(s.tick, now_s_())) {
    if (counters_.statuses_ahead++ == 0) {
      spdlog::warn("a status of tick {}, further than the world can be: dropped (and any more)", s.tick);
    }
    return;
  }
  statuses_.push_back(s);
  drain();
}

// A status is complete when we hold as many reports with ticks up to its
// tick as the world counted; counting all received reports would be wrong,
// since another robot's later reports may already be here.
bool MonitorNode::complete(const WorldStatus& s) const {
  uint64_t have = released_;
  for (const auto& r : pending_) have += r.tick <= s.tick;
  return have >= s.reports_total;
}

void MonitorNode::drain() {
  while (!statuses_.empty() && complete(statuses_.front())) {
    const WorldStatus s = statuses_.front();
    statuses_.pop_front();
    take(s);
  }
}

void MonitorNode::force_pending() {
  while (!statuses_.empty()) {
    const WorldStatus s = statuses_.front();
    statuses_.pop_front();
    if (!complete(s)) ++counters_.statuses_forced;
    take(s);
  }
}

void MonitorNode::take(const WorldStatus& s) {
  release_reports_up_to(s.tick);
  last_status_ = s;
  metrics_.on_status(s);
  metrics_.advance_to(s.tick);
  taken_tick_ = std::max(taken_tick_, s.tick);
  any_taken_ = true;
  write_new_samples();
}

void MonitorNode::release_reports_up_to(uint64_t tick) {
  if (pending_.empty()) return;
  // (tick, robot) order: the order the one-process swarm produces them in.
  std::sort(pending_.begin(), pending_.end(), [](const EvaluationReport& a, const EvaluationReport& b) {
    return std::tie(a.tick, a.robot_id) < std::tie(b.tick, b.robot_id);
  });
  size_t n = 0;
  for (; n < pending_.size() && pending_[n].tick <= tick; ++n) {
    metrics_.on_report(pending_[n]);
    ++released_;
    released_next_[pending_[n].robot_id] = pending_[n].tick + 1;
    if (out_) out_->write_evaluation(pending_[n]);
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
}

void MonitorNode::anchor(uint64_t tick) {
  bound_.emplace(any_taken_ ? std::max(tick, taken_tick_) : tick, now_s_());
  std::vector<EvaluationReport> held;
  held.swap(held_);
  for (const auto& r : held) on_report(r);
}

void MonitorNode::finish(uint64_t ticks) {
  // No status ever came: what was held is judged against the run's end.
  if (now_s_ && !bound_) anchor(ticks);
  force_pending();
  release_reports_up_to(ticks);
  metrics_.advance_to(ticks);
  write_new_samples();
}

void MonitorNode::write_new_samples() {
  const auto& samples = metrics_.samples();
  for (; written_ < samples.size(); ++written_) {
    if (out_) out_->write_sample(samples[written_]);
  }
}

void MonitorNode::restore(const SwarmMetrics::State& s) {
  metrics_.restore(s);
  written_ = metrics_.samples().size();
  pending_.clear();
  statuses_.clear();
  std::fill(next_tick_.begin(), next_tick_.end(), 0);
  std::fill(released_next_.begin(), released_next_.end(), 0);
  released_ = 0;
  any_taken_ = false;
  taken_tick_ = 0;
}

MonitorNode::ResumeState MonitorNode::resume_state() const {
  return {metrics_.state(), released_next_, released_, taken_tick_, any_taken_};
}


std::string implausible_report(const EvaluationReport& r, const ReportLimits& limits, uint64_t previous_end) {
  if (r.tau < limits.tau_min || r.tau > limits.tau_max) {
    return "tau " + std::to_string(r.tau) + " outside [" + std::to_string(limits.tau_min) + ", " +
           std::to_string(limits.tau_max) + "]";
  }
  // The robot's own formula (robot_node/robot.cc), so the same bits.
  const double f = 100.0 * static_cast<double>(r.plants) / static_cast<double>(r.tau);
  if (!(std::fabs(r.fitness - f) <= 1e-9 * std::max(1.0, f))) {
    return "fitness " + util::format_number(r.fitness) + " is not 100 x " + std::to_string(r.plants) +
           " plants / tau " + std::to_string(r.tau);
  }
  if (!(r.fitness <= limits.max_fitness)) {
    return "fitness " + util::format_number(r.fitness) + " above what plants allow";
  }
  if (!(r.genome_fitness >= 0 && r.genome_fitness <= limits.max_fitness)) {
    return "genome fitness " + util::format_number(r.genome_fitness) + " outside [0, " +
           util::format_number(limits.max_fitness) + "]";
  }
  // Evaluations follow each other, tau frames each: one ends at least tau
  // ticks after the previous one (the first, at tick tau - 1 or later).
  const uint64_t earliest = previous_end == UINT64_MAX ? r.tau - 1 : previous_end + r.tau;
  if (r.tick < earliest) {
    return "an evaluation of tau " + std::to_string(r.tau) + " cannot end at tick " + std::to_string(r.tick) +
           (previous_end == UINT64_MAX ? "" : ", after the previous one ended at " + std::to_string(previous_end));
  }
  return "";
}

void MonitorNode::bound_ticks(std::function<double()> now_s) {
  now_s_ = std::move(now_s);
  bound_.reset();
}

bool MonitorNode::plausible_tick(uint64_t tick) const { return !bound_ || bound_->plausible(tick, now_s_()); }

void MonitorNode::resume(const ResumeState& s) {
  metrics_.restore(s.metrics);
  written_ = metrics_.samples().size();
  pending_.clear();
  statuses_.clear();
  next_tick_ = s.next_tick;
  released_next_ = s.next_tick;
  released_ = s.released;
  taken_tick_ = s.taken_tick;
  any_taken_ = s.any_taken;
}

}  // namespace swarm::monitor
