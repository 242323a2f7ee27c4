#include "dds/network_flags.h"

#include <cstdlib>

#include "core/messages.h"
#include "core/run_partition.h"
#include "util/file_io.h"
#include "util/id_claim.h"
#include "util/text.h"

namespace swarm::dds {
namespace {
// Cyclone's own XML files are a few kilobytes.
constexpr uint64_t kMaxDdsConfigBytes = 1u << 20;
}  // namespace

std::vector<std::string> network_flag_names() { return {"domain", "dds-config", "secure", "run"}; }
std::vector<std::string> network_bool_flag_names() { return {"multicast"}; }

std::string load_network_flags(const util::Flags& flags, uint32_t* domain_out, NetworkDef* net_out) {
  NetworkDef net;
  const char* env = std::getenv("SWARM_DOMAIN");
  const std::string domain = flags.get("domain", env ? env : "0");
  uint64_t d = 0;
  if (!util::parse_u64(domain, &d) || d > 229) {
    return "--domain must be a whole number in [0, 229], got '" + domain + "'";
  }
  net.multicast = flags.has("multicast");
  if (net.multicast && flags.has("dds-config")) {
    return "--multicast changes the built-in configuration; with --dds-config, say multicast in that file";
  }
  if (flags.has("dds-config")) {
    const std::string& path = flags.get("dds-config");
    if (auto why = util::read_input_file(path, kMaxDdsConfigBytes, "a Cyclone configuration", &net.config_xml);
        !why.empty()) {
      return "--dds-config " + path + ": " + why;
    }
  }
  const char* run = std::getenv("SWARM_RUN");
  net.run = flags.get("run", run ? run : "");
  if (auto why = run_name_problem(net.run); !why.empty()) return "--run '" + net.run + "' " + why;
  const char* secure = std::getenv("SWARM_SECURE");
  net.security.dir = flags.get("secure", secure ? secure : "");
  *domain_out = static_cast<uint32_t>(d);
  *net_out = std::move(net);
  return "";
}

std::string check_unicast_capacity(uint32_t robots, const NetworkDef& net) {
  if (net.multicast || !net.config_xml.empty() || static_cast<int>(robots) + 5 <= net.max_participant_index) {
    return "";
  }
  return "a unicast swarm on one host holds at most " + std::to_string(net.max_participant_index - 5) +
         " robots (Cyclone numbers 2 ports per participant within 250 per domain), not " +
         std::to_string(robots) + "; run it with multicast (--multicast, or launch/swarm_launch.sh --netns)";
}

bool set_security_identity(const char* program, const std::string& identity, NetworkDef* net, std::ostream& err) {
  if (net->security.dir.empty()) return true;
  net->security.identity = identity;
  if (auto why = check_security(net->security); !why.empty()) {
    err << program << ": --secure: " << why << "\n";
    return false;
  }
  err << program << ": DDS Security on, presenting " << identity << " (" << net->security.dir << ")\n";
  return true;
}

bool set_robot_security_identity(uint32_t robots, const std::string& claims_dir, uint32_t* id, NetworkDef* net,
                                 std::ostream& err) {
  if (net->security.dir.empty()) return true;
  // A robot given --id holds its claim as well, so that one without takes
  // another.
  const bool given = *id != kAnyRobotId;
  if (auto why = util::claim_id(claims_dir, robots, id); !why.empty()) {
    err << "robot_node: --secure" << (given ? "" : " without --id") << ": " << why << "\n";
    return false;
  }
  return set_security_identity("robot_node", "robot-" + std::to_string(*id), net, err);
}

std::string parse_gossip_flags(const util::Flags& flags, uint32_t robots, uint32_t cache_size,
                               GossipAddressing* def) {
  if (!parse_gossip_writers(flags.get("gossip-writers", "groups"), &def->writers)) {
    return "--gossip-writers must be all, cache or groups, got '" + flags.get("gossip-writers") + "'";
  }
  def->max_writers = def->writers == GossipWriters::kCache ? 2ull * cache_size : 64;
  def->groups = cache_size;
  uint64_t v = 0;
  if (flags.has("gossip-groups")) {
    if (!util::parse_u64(flags.get("gossip-groups"), &v) || v == 0 || v > robots) {
      return "--gossip-groups must be in [1, " + std::to_string(robots) + "], got '" +
             flags.get("gossip-groups") + "'";
    }
    def->groups = static_cast<uint32_t>(v);
  }
  if (flags.has("max-gossip-writers")) {
    if (!util::parse_u64(flags.get("max-gossip-writers"), &v) || v == 0) {
      return "--max-gossip-writers must be >= 1, got '" + flags.get("max-gossip-writers") + "'";
    }
    def->max_writers = v;
  }
  return "";
}

}  // namespace swarm::dds
