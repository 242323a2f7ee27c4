#pragma once
// What the three processes of the distributed swarm (world_server,
// robot_node, monitor) share on their command lines: the experiment flags
// of swarm_run, the DDS domain, the Cyclone configuration, and logging into
// the run folder. Header-only; the programs' own glue, included by nothing
// outside apps/.

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <charconv>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "dds/dds_config.h"
#include "util/file_io.h"
#include "util/flags.h"
#include "util/stop.h"
#include "util/text.h"
#include "experiment/experiment.h"

namespace swarm::apps {

inline std::vector<std::string> process_flag_names(std::vector<std::string> extra) {
  auto names = experiment::experiment_flag_names();
  names.insert(names.end(), {"domain", "dds-config", "log", "secure"});
  names.insert(names.end(), extra.begin(), extra.end());
  return names;
}

// The boolean flags every process takes, and `extra`.
inline std::vector<std::string> process_bool_flag_names(std::vector<std::string> extra) {
  extra.push_back("multicast");
  return extra;
}

inline constexpr const char* kProcessFlagsHelp = R"(  --config FILE     experiment file (as for swarm_run); overrides: --tau --seed
                    --ticks --robots --seasons --out (the run folder)
                    --evaluations --compress (what the monitor writes)
  --domain N        DDS domain id of the body; the radio uses N+1 (default 0,
                    or $SWARM_DOMAIN); every process of one swarm needs the same
  --dds-config FILE Cyclone XML to use instead of the built-in loopback one
                    (launch/cyclonedds-lan.xml for a normal LAN)
  --multicast       the built-in configuration with multicast on lo (inside a
                    network namespace made for it: launch/swarm_launch.sh --netns)
  --secure DIR      DDS Security with the CA, certificates and signed
                    permissions in DIR (launch/make_security.sh; or
                    $SWARM_SECURE): only participants with a certificate of
                    that CA join
  --log FILE        log file (default: <run folder>/<process>.log)
)";

// Seconds from `t` to now, on the steady clock every program waits by.
inline double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct ProcessSetup {
  experiment::Setup setup;
  uint32_t domain = 0;
  dds::NetworkDef net;
};

// --domain (or $SWARM_DOMAIN), --multicast and --dds-config; on error
// prints it and returns false (exit 2).
inline bool load_network_flags(const util::Flags& flags, const char* program, uint32_t* domain_out,
                               dds::NetworkDef* net_out);

// Parses the shared flags; on error prints it and returns false (exit 2).
inline bool load_process_setup(const util::Flags& flags, const char* program, ProcessSetup* out) {
  const auto errors = experiment::load_setup(flags.get("config"), experiment::overrides_from(flags), &out->setup);
  if (!errors.empty()) {
    std::cerr << experiment::to_string(errors);
    return false;
  }
  if (!load_network_flags(flags, program, &out->domain, &out->net)) return false;
  // Unicast discovery on one host gives each participant a numbered pair of
  // ports, 2 per participant within the 250 Cyclone keeps per domain: a
  // swarm of N robots has N + 2 participants (and an inspector) there.
  const auto robots = static_cast<int>(out->setup.world.robot_count);
  if (!out->net.multicast && out->net.config_xml.empty() &&
      robots + 5 > out->net.max_participant_index) {
    std::cerr << program << ": a unicast swarm on one host holds at most "
              << out->net.max_participant_index - 5 << " robots (Cyclone numbers 2 ports per "
              << "participant within 250 per domain), not " << robots
              << "; run it with multicast (--multicast, or launch/swarm_launch.sh --netns)\n";
    return false;
  }
  return true;
}

inline bool load_network_flags(const util::Flags& flags, const char* program, uint32_t* domain_out,
                               dds::NetworkDef* net_out) {
  struct {
    uint32_t domain = 0;
    dds::NetworkDef net;
  } parsed, *out = &parsed;
  const char* env = std::getenv("SWARM_DOMAIN");
  const std::string domain = flags.get("domain", env ? env : "0");
  uint64_t d = 0;
  if (!util::parse_u64(domain, &d) || d > 229) {
    std::cerr << program << ": --domain must be a whole number in [0, 229], got '" << domain
              << "'\n";
    return false;
  }
  out->domain = static_cast<uint32_t>(d);
  out->net.multicast = flags.has("multicast");
  if (out->net.multicast && flags.has("dds-config")) {
    std::cerr << program << ": --multicast changes the built-in configuration; with "
              << "--dds-config, say multicast in that file\n";
    return false;
  }
  if (flags.has("dds-config")) {
    if (!util::read_file(flags.get("dds-config"), &out->net.config_xml)) {
      std::cerr << program << ": cannot read --dds-config " << flags.get("dds-config") << "\n";
      return false;
    }
  }
  // The identity is the program's to set (set_security_identity): a
  // robot's certificate is named for its id.
  const char* secure = std::getenv("SWARM_SECURE");
  out->net.security.dir = flags.get("secure", secure ? secure : "");
  *domain_out = parsed.domain;
  *net_out = std::move(parsed.net);
  return true;
}

// --secure DIR: this participant presents `identity`'s certificate
// (launch/make_security.sh). On error prints it and returns false (exit 2).
inline bool set_security_identity(const char* program, const std::string& identity, dds::NetworkDef* net) {
  if (net->security.dir.empty()) return true;
  net->security.identity = identity;
  if (auto why = dds::check_security(net->security); !why.empty()) {
    std::cerr << program << ": --secure: " << why << "\n";
    return false;
  }
  std::cerr << program << ": DDS Security on, presenting " << identity << " (" << net->security.dir << ")\n";
  return true;
}

// Logs to the run folder (and warnings to stderr).
inline void setup_logging(const util::Flags& flags, const std::string& out_dir, const std::string& name) {
  const std::string path = flags.get("log", out_dir + "/" + name + ".log");
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  try {
    auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, false);
    auto err = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    err->set_level(spdlog::level::warn);
    auto logger = std::make_shared<spdlog::logger>(name, spdlog::sinks_init_list{file, err});
    logger->set_level(spdlog::level::info);
    logger->flush_on(spdlog::level::info);
    spdlog::set_default_logger(logger);
  } catch (const spdlog::spdlog_ex& e) {
    std::cerr << name << ": cannot log to " << path << ": " << e.what() << "\n";
  }
}

}  // namespace swarm::apps
