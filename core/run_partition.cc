#include "core/run_partition.h"

#include "core/messages.h"

namespace swarm {

std::string run_name_problem(const std::string& run) {
  if (run.size() > 64) return "is longer than 64 characters";
  for (const char c : run) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return "may hold only letters, digits, '_' and '-'";
  }
  return "";
}

std::string in_run(const std::string& run, const std::string& name) {
  return run.empty() ? name : run + "." + name;
}

std::vector<std::string> in_run(const std::string& run, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  out.reserve(names.size());
  for (const std::string& n : names) out.push_back(in_run(run, n));
  return out;
}

std::vector<std::string> body_partitions(const std::string& run) {
  if (run.empty()) return {};
  return {run};
}

std::vector<std::string> watched_partitions(const std::string& run, const std::vector<std::string>& names) {
  if (!run.empty()) return in_run(run, names);
  std::vector<std::string> out = names;
  for (const std::string& n : names) out.push_back("*." + n);
  return out;
}

std::vector<std::string> watched_body_partitions(const std::string& run) {
  if (run.empty()) return {"*"};
  return {run, in_run(run, "from.*")};
}

std::string speaker_partition(const std::string& run, uint32_t robot) {
  return in_run(run, robot == kAnyRobotId ? std::string("from.any") : "from." + std::to_string(robot));
}

std::string replay_speaker_partition(const std::string& run) { return in_run(run, "from.replay"); }

std::vector<std::string> speakers_partitions(const std::string& run) { return {in_run(run, "from.*")}; }

std::string from_robot(const std::string& partition, uint32_t robot) {
  return partition + ".from." + std::to_string(robot);
}

std::string from_any_robot(const std::string& partition) { return partition + ".from.*"; }

uint32_t robot_named(const std::vector<std::string>& partitions) {
  uint32_t named = kNamesNoRobot;
  for (const std::string& p : partitions) {
    size_t at = p.rfind("from.");
    while (at != std::string::npos && at > 0 && p[at - 1] != '.') at = p.rfind("from.", at - 1);
    if (at == std::string::npos) continue;
    const std::string rest = p.substr(at + 5);
    if (rest == "any" || rest == "replay") continue;
    // A robot's id as speaker_partition writes it: 1 to 9 digits, no
    // leading zero.
    const bool number = !rest.empty() && rest.size() <= 9 && (rest[0] != '0' || rest.size() == 1) &&
                        rest.find_first_not_of("0123456789") == std::string::npos;
    if (!number) return kNamesUnclear;
    const auto k = static_cast<uint32_t>(std::stoul(rest));
    if (named != kNamesNoRobot && named != k) return kNamesUnclear;
    named = k;
  }
  return named;
}

}  // namespace swarm
