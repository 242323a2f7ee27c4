#include "world_server/world_lines.h"

#include <cstdio>

#include "util/text.h"

namespace swarm::world {

std::string progress_line(uint64_t tick, uint64_t ticks, double seconds, uint32_t present, uint32_t robots) {
  const double rate = seconds > 0 ? static_cast<double>(tick) / seconds : 0;
  // "?" before a rate is measured (format_duration).
  const std::string eta = util::format_duration(rate > 0 && ticks >= tick ? static_cast<double>(ticks - tick) / rate : -1);
  char line[200];
  std::snprintf(line, sizeof line, "tick %llu/%llu  %.0f ticks/s  robots present %u/%u  ETA %s",
                static_cast<unsigned long long>(tick), static_cast<unsigned long long>(ticks), rate, present,
                robots, eta.c_str());
  return line;
}

std::string final_line(uint64_t ticks_done, const RunStats& run, uint64_t motors_rejected, uint64_t late_motors,
                       const std::string& malformed, int exit_status) {
  const long long rate = run.seconds > 0 ? static_cast<long long>(static_cast<double>(ticks_done) / run.seconds) : 0;
  return "world_server: " + std::to_string(ticks_done) + " ticks in " + util::format_duration(run.seconds) + " (" +
         std::to_string(rate) + " ticks/s), deadlines missed " + std::to_string(run.deadlines_missed) +
         ", frames republished " + std::to_string(run.republished) + ", late motors " + std::to_string(late_motors) +
         "; dropped: " + std::to_string(motors_rejected) + " motors rejected, " + malformed + "; " +
         util::exit_meaning(exit_status);
}

}  // namespace swarm::world
