#include "report/spread.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

#include "report/evaluation_rows.h"

namespace swarm::report {
namespace {

// Which founders a genome descends from: bit k of word k / 64.
using Bits = std::vector<uint64_t>;

void merge_into(Bits& to, const Bits& from) {
  if (to.size() < from.size()) to.resize(from.size(), 0);
  for (size_t i = 0; i < from.size(); ++i) to[i] |= from[i];
}

struct Tracked {
  std::vector<uint8_t> robots;  // reached
  bool done = false;            // reached 90%: no longer followed
};

}  // namespace

std::string genome_spread(const std::function<bool(std::string&)>& next_line, const std::string& file,
                          uint32_t robots, uint64_t every_ticks, std::vector<SpreadFounder>* out) {
  out->clear();
  if (every_ticks == 0) return file + ": the founders' spacing must be > 0 ticks";
  EvaluationReader in(next_line, file, kRobotColumn | kTickColumn | kIsChildColumn | kGenomeColumn | kParentColumns);
  if (std::string why = in.read_header(); !why.empty()) return why;
  struct Row {
    uint32_t robot;
    uint64_t tick, id, pa, pb;
  };
  std::vector<Row> rows;
  uint64_t max_robot = 0;
  EvaluationRow e;
  while (in.next(&e)) {
    if (e.robot >= 100000) {
      return in.file() + ":" + std::to_string(in.line()) + ": not an evaluation row: column 'robot_id': " +
             std::to_string(e.robot) + " is more robots than --spread follows (100000)";
    }
    if (!e.is_child) continue;
    max_robot = std::max(max_robot, e.robot);
    rows.push_back({static_cast<uint32_t>(e.robot), e.tick, e.genome_id, e.parent_a, e.parent_b});
  }
  if (!in.error().empty()) return in.error();
  const uint32_t n = robots != 0 ? robots : static_cast<uint32_t>(max_robot + 1);
  if (rows.empty()) return "";
  // Children are written in tick order per robot, and the monitor releases
  // ticks in order: sorting by tick keeps every parent before its children.
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.tick < b.tick; });
  const uint32_t half = (n + 1) / 2, ninety = (9 * n + 9) / 10;
  std::unordered_map<uint64_t, Bits> descends;  // genome -> founders it descends from
  std::vector<Tracked> tracked;
  Bits done_mask;  // founders no longer followed
  uint64_t next_founder_tick = 0;
  for (const Row& r : rows) {
    Bits bits;
    for (uint64_t p : {r.pa, r.pb}) {
      if (const auto it = descends.find(p); it != descends.end()) merge_into(bits, it->second);
    }
    for (size_t w = 0; w < bits.size() && w < done_mask.size(); ++w) bits[w] &= ~done_mask[w];
    if (r.tick >= next_founder_tick) {
      const size_t k = out->size();
      out->push_back({r.id, r.robot, r.tick, 1, SpreadFounder::kNever, SpreadFounder::kNever});
      tracked.push_back({std::vector<uint8_t>(n, 0), false});
      if (r.robot < n) tracked[k].robots[r.robot] = 1;
      if (bits.size() <= k / 64) bits.resize(k / 64 + 1, 0);
      bits[k / 64] |= 1ull << (k % 64);
      next_founder_tick = (r.tick / every_ticks + 1) * every_ticks;
    }
    for (size_t w = 0; w < bits.size(); ++w) {
      for (uint64_t word = bits[w]; word != 0; word &= word - 1) {
        const size_t k = w * 64 + static_cast<size_t>(__builtin_ctzll(word));
        Tracked& t = tracked[k];
        if (r.robot >= n || t.robots[r.robot]) continue;
        t.robots[r.robot] = 1;
        SpreadFounder& f = (*out)[k];
        ++f.reached;
        if (f.reached >= half && f.to_half == SpreadFounder::kNever) f.to_half = r.tick - f.tick;
        if (f.reached >= ninety && f.to_90 == SpreadFounder::kNever) {
          f.to_90 = r.tick - f.tick;
          t.done = true;
          t.robots = {};
          if (done_mask.size() <= k / 64) done_mask.resize(k / 64 + 1, 0);
          done_mask[k / 64] |= 1ull << (k % 64);
        }
      }
    }
    bool any = false;
    for (uint64_t w : bits) any = any || w != 0;
    if (any) descends.emplace(r.id, std::move(bits));
  }
  return "";
}

std::string spread_table(const std::vector<SpreadFounder>& founders, uint64_t bin_ticks) {
  std::string s =
      "| founders' ticks | founders | reached 50% | median, largest ticks to 50% | reached 90% | "
      "median, largest ticks to 90% |\n|---|---:|---:|---|---:|---|\n";
  if (bin_ticks == 0 || founders.empty()) return s;
  const uint64_t last = founders.back().tick / bin_ticks;
  char buf[256];
  const auto cell = [](std::vector<uint64_t> v) {
    if (v.empty()) return std::string("-");
    std::sort(v.begin(), v.end());
    return std::to_string(v[(v.size() - 1) / 2]) + ", " + std::to_string(v.back());
  };
  for (uint64_t b = 0; b <= last; ++b) {
    uint64_t count = 0;
    std::vector<uint64_t> half, ninety;
    for (const SpreadFounder& f : founders) {
      if (f.tick / bin_ticks != b) continue;
      ++count;
      if (f.to_half != SpreadFounder::kNever) half.push_back(f.to_half);
      if (f.to_90 != SpreadFounder::kNever) ninety.push_back(f.to_90);
    }
    if (count == 0) continue;
    std::snprintf(buf, sizeof buf, "| %.2fM-%.2fM | %llu | %.2f | %s | %.2f | %s |\n", b * bin_ticks / 1e6,
                  (b + 1) * bin_ticks / 1e6, static_cast<unsigned long long>(count),
                  static_cast<double>(half.size()) / static_cast<double>(count), cell(half).c_str(),
                  static_cast<double>(ninety.size()) / static_cast<double>(count), cell(ninety).c_str());
    s += buf;
  }
  return s;
}

}  // namespace swarm::report
