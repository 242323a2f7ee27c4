#include "core/crash_plan.h"

#include <algorithm>

#include "core/rng.h"

namespace swarm {
namespace {

constexpr uint64_t kForever = UINT64_MAX;

uint64_t end_of(uint64_t restart_tick) { return restart_tick == 0 ? kForever : restart_tick; }

}  // namespace

std::string plan_crashes(const std::vector<CrashDef>& defs, uint32_t robots, uint64_t seed,
                         std::vector<CrashEvent>* out, size_t* bad_entry) {
  std::vector<CrashEvent> plan;
  Rng rng(seed, Rng::kCrashStream);
  for (size_t i = 0; i < defs.size(); ++i) {
    const CrashDef& d = defs[i];
    const uint64_t end = end_of(d.restart_tick);
    std::vector<uint32_t> free;
    for (uint32_t r = 0; r < robots; ++r) {
      const bool taken = std::any_of(plan.begin(), plan.end(), [&](const CrashEvent& e) {
        const bool overlaps = e.at_tick < end && d.at_tick < end_of(e.restart_tick);
        return overlaps && std::binary_search(e.ids.begin(), e.ids.end(), r);
      });
      if (!taken) free.push_back(r);
    }
    if (d.robots > free.size()) {
      if (bad_entry != nullptr) *bad_entry = i;
      return "crash " + std::to_string(i + 1) + " kills " + std::to_string(d.robots) + " robots, but only " +
             std::to_string(free.size()) + " of " + std::to_string(robots) +
             " are alive throughout its window";
    }
    // The first d.robots of a partial Fisher-Yates shuffle.
    for (uint32_t k = 0; k < d.robots; ++k) {
      const uint32_t j = k + rng.below(static_cast<uint32_t>(free.size()) - k);
      std::swap(free[k], free[j]);
    }
    CrashEvent e{d.at_tick, d.restart_tick, {free.begin(), free.begin() + d.robots}};
    std::sort(e.ids.begin(), e.ids.end());
    plan.push_back(std::move(e));
  }
  *out = std::move(plan);
  return "";
}

const CrashEvent* crash_at(const std::vector<CrashEvent>& plan, uint32_t robot, uint64_t tick) {
  for (const CrashEvent& e : plan) {
    if (e.at_tick <= tick && tick < end_of(e.restart_tick) && std::binary_search(e.ids.begin(), e.ids.end(), robot)) {
      return &e;
    }
  }
  return nullptr;
}

bool down_at(const std::vector<CrashEvent>& plan, uint32_t robot, uint64_t tick) {
  return crash_at(plan, robot, tick) != nullptr;
}

std::string describe(const CrashEvent& e) {
  std::string ids;
  for (size_t i = 0; i < e.ids.size(); ++i) {
    if (i > 0) ids += i + 1 == e.ids.size() ? " and " : ", ";
    ids += std::to_string(e.ids[i]);
  }
  return (e.ids.size() == 1 ? "robot " : "robots ") + ids + " killed at tick " + std::to_string(e.at_tick) +
         (e.restart_tick == 0 ? ", never restarted" : ", restarted at " + std::to_string(e.restart_tick));
}

}  // namespace swarm
