#include "core/identity.h"

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace swarm {
namespace {

// ';' and '=' separate; a value must not carry them.
std::string clean(std::string v) {
  for (char& c : v) {
    if (c == ';' || c == '=' || static_cast<unsigned char>(c) < 0x20) c = '_';
  }
  return v;
}

bool to_int(const std::string& s, int64_t* out) {
  try {
    size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used != s.size()) return false;
    *out = v;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::string format_identity(const Identity& id) {
  std::string s = "swarm;role=" + clean(id.role);
  if (id.robot >= 0) s += ";robot=" + std::to_string(id.robot);
  s += ";host=" + clean(id.host) + ";pid=" + std::to_string(id.pid) + ";process=" + clean(id.process);
  return s;
}

bool parse_identity(const std::string& user_data, Identity* out) {
  if (user_data.rfind("swarm;", 0) != 0) return false;
  Identity id;
  std::istringstream in(user_data.substr(6));
  std::string part;
  while (std::getline(in, part, ';')) {
    const auto eq = part.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = part.substr(0, eq), v = part.substr(eq + 1);
    if (k == "role") id.role = v;
    else if (k == "robot" && !to_int(v, &id.robot)) return false;
    else if (k == "host") id.host = v;
    else if (k == "pid" && !to_int(v, &id.pid)) return false;
    else if (k == "process") id.process = v;
  }
  if (id.role.empty()) return false;
  *out = id;
  return true;
}

Identity this_process(const std::string& role, int64_t robot) {
  Identity id;
  id.role = role;
  id.robot = robot;
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0) id.host = host;
  id.pid = getpid();
  std::ifstream comm("/proc/self/comm");
  std::getline(comm, id.process);
  return id;
}

}  // namespace swarm
