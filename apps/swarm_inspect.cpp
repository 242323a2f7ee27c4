// swarm_inspect: a DDS traffic inspector that knows the swarm (issue 15,
// docs/inspect.md). A passive participant on a live swarm's body and radio
// domains (dds/dds_inspector.h) that feeds the views (inspect/views.h) and
// prints them (inspect/print.h); here: flags, the watch loop, record and
// replay.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "apps/process.h"
#include "dds/dds_inspector.h"
#include "dds/dds_replayer.h"
#include "dds/dds_topics.h"
#include "util/file_io.h"
#include "util/stop.h"
#include "util/wall_clock.h"
#include "inspect/command.h"
#include "inspect/print.h"
#include "inspect/recording.h"
#include "inspect/views.h"

namespace {

using Clock = std::chrono::steady_clock;
using swarm::apps::since;
using swarm::inspect::InspectOptions;
using swarm::inspect::Json;
using swarm::inspect::num;

constexpr const char* kUsage = R"(usage: swarm_inspect COMMAND [options]

Watches a live swarm's DDS traffic without disturbing it (best-effort
readers only). Commands:
  ls              participants (role, robot, host, pid, process), topics
                  with type names, readers and writers with QoS; flags
                  writers without readers and QoS mismatches
  echo TOPIC      decoded samples of TOPIC (swarm_frame, swarm_motor,
                  swarm_status, swarm_control, swarm_report,
                  swarm_robot_stats, swarm_lockstep, swarm_join,
                  swarm_join_reply, swarm_gossip)
  hz, bw          every topic at once: rate, interval min/max/std, bytes/s,
                  mean and largest sample (the same table)
  links           gossip per (from, to): sent, received, lost, duplicated,
                  reordered, one-way latency (as the robots count them)
  ticks           lockstep wait per tick (frame out to last motor in) as a
                  histogram, the slowest robots, deadlines missed, absent
  robots          one row per robot: tick, evaluations, tau, fitness, cache
                  fill, gossip in/out/lost, rejections by reason
  gossip          the overlay: who exchanged with whom, strongly connected
                  components, in-degrees, item ages, and how fast a new
                  genome spreads (ticks from birth to half, 90% and all of
                  the watched robots)
  record FILE     samples (all topics, or --topic a,b) to FILE, as they
                  travelled (idl/recording.proto; docs/inspect.md)
  replay FILE     a recording back onto --domain (default 0), paced as it
                  was recorded (--rate X: X times as fast; 0: at once), for
                  the other commands to inspect

Options:
  --domain N        the swarm's DDS domain (body N, radio N+1; default 0 or
                    $SWARM_DOMAIN)
  --dds-config FILE Cyclone XML instead of the built-in loopback one
  --multicast       the built-in configuration with multicast on lo
  --secure DIR      a DDS Security swarm's folder (launch/make_security.sh):
                    the inspector presents its `inspect` certificate
  --seconds S       watch S seconds, print, exit (default: refresh every
                    second until Ctrl-C)
  --json            JSON Lines: one object per line
  --reliable        reliable readers on the body topics: nothing lost, but a
                    slow inspector then holds up the writers (for replays)
  echo: --robot K   only samples about robot K
        --field a.b[,c.d]  only these fields (dotted paths; items.0.robot)
        --count N   stop after N samples
        --csv       one CSV row per sample (header first)
        --genes     gossip with its genes (43 kB a message)
  gossip: --dot FILE  the overlay as Graphviz; --png FILE  rendered (Debian's
                    graphviz, `dot`)
        --receivers K  read the gossip to robots 0..K-1 only (default 10; 0:
                    to every robot): the genome spread is timed on them, at
                    K/N of the cost of reading all the swarm's gossip
        --gossip-groups G  the swarm's robots address gossip in G groups
                    (robot_node --gossip-groups; default their cache size, 20)
  hz, bw, record: --topic a,b  only these topics
  hz, bw: --duty F  read the busy topics (swarm_frame, swarm_motor,
                    swarm_status: every tick; swarm_gossip) for the first F
                    of every 10 s (default 0.1; 1: all the time), their rates
                    from the intervals within those bursts: on a unicast
                    domain each reader of them costs every writer one more
                    send a sample (docs/inspect.md, "Cost")
  replay: --rate X  pace (default 1); --wait-readers S  wait up to S seconds
                    (default 5) for a reader before the first sample; a
                    reliable reader that lags is waited for, up to 30 s a
                    sample, and a sample not written makes the exit status 1
  --help            this text
Exit status: 0 done, 1 no swarm seen (after --seconds, or 10 s) or a DDS
failure, 2 bad arguments.
)";

// Runs Graphviz: dot -Tpng IN -o OUT. "" or why not.
std::string render_png(const std::string& in, const std::string& out) {
  const char* argv[] = {"dot", "-Tpng", in.c_str(), "-o", out.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "dot", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) {
    return "cannot run Graphviz's dot (apt-get install graphviz)";
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return "dot failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  }
  return "";
}

// gossip --dot/--png: the overlay to a file, rendered if asked.
void write_overlay(const swarm::inspect::Views& v, std::string dot, const std::string& png) {
  std::string temp_dot;
  if (!png.empty() && dot.empty()) dot = temp_dot = png + ".dot";
  const std::filesystem::path path(dot);
  const std::string dir = path.has_parent_path() ? path.parent_path().string() : ".";
  if (auto why = swarm::util::write_file_atomically(dir, path.filename().string(), swarm::inspect::overlay_dot(v));
      !why.empty()) {
    std::cerr << "swarm_inspect: " << why << "\n";
    return;
  }
  if (!png.empty()) {
    if (auto why = render_png(dot, png); !why.empty()) std::cerr << "swarm_inspect: --png: " << why << "\n";
  }
  if (!temp_dot.empty()) std::remove(temp_dot.c_str());
}

// replay FILE: paced by the recorder's receive times (x --rate).
int replay(const InspectOptions& o, const swarm::dds::InspectDef& def) {
  swarm::inspect::RecordReader reader;
  if (auto why = reader.open(o.file); !why.empty()) {
    std::cerr << "swarm_inspect: " << why << "\n";
    return 2;
  }
  std::vector<std::string> topics(reader.header().topics().begin(), reader.header().topics().end());
  for (const auto& t : topics) {
    const auto& all = swarm::dds::swarm_topics();
    if (std::find(all.begin(), all.end(), t) == all.end()) {
      std::cerr << "swarm_inspect: " << o.file << ": unknown topic '" << t << "' in its header\n";
      return 2;
    }
  }
  try {
    swarm::dds::DdsReplayer out(def.domain, def.net, topics);
    // Someone to replay to: a reader of any recorded topic (bounded).
    const auto w0 = Clock::now();
    const auto any_reader = [&] {
      for (const auto& t : topics) {
        if (out.matched(t) > 0) return true;
      }
      return false;
    };
    while (!swarm::util::stop_requested() && !any_reader() && since(w0) < o.wait_readers) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling discovery, bounded
    }
    const auto t0 = Clock::now();
    int64_t first = -1;
    uint64_t n = 0, failed = 0;  // samples written, and not
    swarm::proto::RecordedSample s;
    std::string why;
    while (!swarm::util::stop_requested() && reader.next(&s, &why)) {
      if (first < 0) first = s.received_ns();
      const double wait = swarm::inspect::replay_wait(first, s.received_ns(), o.rate, since(t0));
      if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));  // the pace asked for
      if (auto err = out.write(s.topic(), s.cdr(), DDS_SECS(30)); !err.empty()) {
        std::cerr << "swarm_inspect: " << o.file << ": sample " << n + failed + 1 << ": " << err << "\n";
        ++failed;
      } else {
        ++n;
      }
    }
    out.wait_for_acks(DDS_SECS(2));
    if (!why.empty()) std::cerr << "swarm_inspect: " << why << " (replayed the " << n << " before it)\n";
    std::cerr << "swarm_inspect: replayed " << n << " samples from " << o.file << " onto domain "
              << def.domain << " in " << num("%.1f", since(t0)) << " s";
    if (failed > 0) std::cerr << "; " << failed << " not written";
    std::cerr << "\n";
    return why.empty() && failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "swarm_inspect: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  swarm::util::Flags flags({"domain", "dds-config", "secure", "seconds", "robot", "field", "count", "dot", "png", "topic", "rate",
                      "wait-readers", "duty", "receivers", "gossip-groups"},
                     {"multicast", "json", "csv", "genes", "reliable"});
  if (auto err = flags.parse(argc, argv); !err.empty()) {
    std::cerr << "swarm_inspect: " << err << "\n";
    return 2;
  }
  if (flags.help()) {
    std::cout << kUsage;
    return 0;
  }
  InspectOptions o;
  if (auto why = swarm::inspect::parse_inspect_options(flags, swarm::dds::swarm_topics(), &o); !why.empty()) {
    std::cerr << "swarm_inspect: " << why << "\n";
    return 2;
  }
  swarm::dds::InspectDef def;
  if (!swarm::apps::load_network_flags(flags, "swarm_inspect", &def.domain, &def.net) ||
      !swarm::apps::set_security_identity("swarm_inspect", "inspect", &def.net)) {
    return 2;
  }
  def.topics = swarm::inspect::topics_for(o, swarm::dds::swarm_topics());
  def.keep_cdr = o.command == "record";
  def.reliable = flags.has("reliable");
  if (o.command == "gossip") def.gossip_receivers = static_cast<uint32_t>(o.receivers);
  def.gossip_groups = static_cast<uint32_t>(o.gossip_groups);
  swarm::util::install_stop_handlers();
  if (o.command == "replay") return replay(o, def);
  const bool tty = isatty(STDOUT_FILENO) && !o.json && !o.csv;

  try {
    swarm::dds::DdsInspector insp(def);
    const auto t0 = Clock::now();
    swarm::inspect::RecordWriter recording;
    std::map<std::string, uint64_t> recorded;
    if (o.command == "record") {
      if (auto why = recording.open(o.file, def.domain, swarm::util::wall_ns(), def.topics); !why.empty()) {
        std::cerr << "swarm_inspect: " << why << "\n";
        return 1;
      }
    }
    std::string record_error;
    swarm::inspect::Views views(def.topics, def.gossip_receivers);
    // hz, bw: the busy topics in bursts (TopicRates), all on at the start.
    const swarm::inspect::Bursts bursts{10.0 * o.duty, 10.0};
    std::vector<std::string> sampled;
    if ((o.command == "hz" || o.command == "bw") && o.duty < 1) {
      for (const auto& t : def.topics) {
        if (swarm::inspect::busy_topic(t)) sampled.push_back(t);
      }
    }
    for (const auto& t : sampled) views.rates.set_sampled(t);
    bool burst_on = true;
    swarm::inspect::EchoPrinter echo(o.json  ? swarm::inspect::EchoPrinter::Form::kJson
                                     : o.csv ? swarm::inspect::EchoPrinter::Form::kCsv
                                             : swarm::inspect::EchoPrinter::Form::kText);
    // A swarm is there once a participant says so; without one after the
    // watch (or 10 s), we say so rather than print empty tables.
    const double give_up = o.seconds > 0 ? o.seconds : 10.0;
    bool swarm_seen = false;
    uint64_t echoed = 0;
    auto last_view = Clock::now();
    const auto show = [&](bool final_view) {
      const double now = since(t0);
      const std::string text = swarm::inspect::render_view(o, views, insp.participants(), insp.endpoints(), now);
      if (final_view && o.command == "gossip" && (!o.dot.empty() || !o.png.empty())) {
        write_overlay(views, o.dot, o.png);
      }
      if (tty && !final_view) std::cout << "\033[H\033[2J";
      if (!o.json && o.seconds == 0) std::cout << "swarm_inspect " << o.command << " (" << num("%.0f", now) << " s)\n";
      std::cout << text << std::flush;
    };

    const auto on_sample = [&](const swarm::InspectedSample& s) {
      const double t = since(t0);
      swarm_seen = true;  // samples of the swarm's topics: a swarm is there
      if (views.on_sample(s, t)) {
        std::cerr << "swarm_inspect: " << s.topic << ": a sample fails the swarm's checks: " << s.why << "\n";
      }
      if (o.command == "record" && record_error.empty()) {
        record_error = recording.write(s.topic, s.source_ns, s.received_ns, s.cdr);
        ++recorded[s.topic];
      }
      if (o.command != "echo") return;
      if (o.count && echoed >= o.count) return;
      if (o.robot >= 0 && swarm::inspect::robot_of(s) != o.robot) return;
      Json j = swarm::inspect::to_json(s, o.genes);
      if (!o.fields.empty()) {
        Json some = Json::object();
        for (const auto& f : o.fields) some[f] = swarm::inspect::pick(j, f);
        j = std::move(some);
      }
      ++echoed;
      echo.print(std::cout, s.topic, j);
    };

    while (!swarm::util::stop_requested()) {
      const double now = since(t0);
      if (o.seconds > 0 && now >= o.seconds) break;
      if (!swarm_seen) {
        bool any = false;
        for (const auto& p : insp.participants()) any = any || (p.swarm && p.identity.role != "inspect");
        swarm_seen = any;
        if (!swarm_seen && now >= give_up) break;
      }
      if (!sampled.empty() && bursts.on(now) != burst_on) {
        burst_on = !burst_on;
        for (const auto& t : sampled) {
          insp.listen(t, burst_on);
          if (!burst_on) views.rates.pause(t);
        }
      }
      insp.poll(DDS_MSECS(100), on_sample);
      if (o.command == "record") {
        // Nothing lost on a fault: what was taken is on disk after each poll.
        if (record_error.empty()) record_error = recording.flush();
        if (!record_error.empty()) {
          std::cerr << "swarm_inspect: " << record_error << "\n";
          return 1;
        }
        if (since(last_view) >= 1.0 && isatty(STDERR_FILENO)) {
          last_view = Clock::now();
          std::cerr << "\rrecorded " << recording.samples() << " samples" << std::flush;
        }
      } else if (o.command == "echo") {
        std::cout << std::flush;
        if (o.count && echoed >= o.count) break;
      } else if (o.seconds == 0 && swarm_seen && since(last_view) >= 1.0) {
        last_view = Clock::now();
        show(false);
      }
    }
    if (!swarm_seen) {
      std::cerr << "swarm_inspect: no swarm on domain " << def.domain << " (no participant of the swarm after "
                << num("%.0f", give_up) << " s)\n";
      return 1;
    }
    if (o.command == "record") {
      insp.poll(0, on_sample);  // what came with the stop
      if (record_error.empty()) record_error = recording.flush();
      if (!record_error.empty()) {
        std::cerr << "swarm_inspect: " << record_error << "\n";
        return 1;
      }
      std::cerr << (isatty(STDERR_FILENO) ? "\r" : "") << "swarm_inspect: recorded "
                << recording.samples() << " samples to " << o.file << " in " << num("%.1f", since(t0))
                << " s:";
      for (const auto& [t, n] : recorded) std::cerr << " " << t << " " << n;
      std::cerr << "\n";
      if (o.json) {
        Json j{{"file", o.file}, {"samples", recording.samples()}, {"topics", Json(recorded)}};
        std::cout << j.dump() << "\n";
      }
    } else if (o.command != "echo") {
      show(true);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "swarm_inspect: " << e.what() << "\n";
    return 1;
  }
}
