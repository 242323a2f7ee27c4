#include "core/run_partition.h"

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
  return {run};
}

}  // namespace swarm
