#include "view/serve.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <ostream>

#include "monitor/swarm_metrics.h"
#include "monitor/view_file.h"
#include "util/progress_line.h"
#include "util/stop.h"
#include "util/text.h"
#include "util/wall_clock.h"
#include "view/live.h"
#include "view/recorded.h"
#include "view/viewer.h"
#include "view/web_server.h"

namespace swarm::view {
namespace {

// How often the pages are sent what changed (Viewer::kMaxFps).
constexpr auto kPeriod = std::chrono::microseconds(int64_t(1e6 / Viewer::kMaxFps));

// Reads the whole file (a view file, or a recording), thinned to the
// budget; the fault, if any, is kept for the page (the frames before it
// are shown).
void load(const ServeDef& def, const LiveReader& live, Replay* r, std::ostream& err) {
  r->source = def.source;
  monitor::ViewReader reader;
  if (auto e = reader.open(def.source); !e.empty()) {
    r->fault = e;
    bool is_recording = false;
    if (!live.read_recording || std::filesystem::is_directory(def.source)) return;
    RecordedReplay recorded(size_t(def.memory_mb) << 20);
    util::ProgressLine progress(def.quiet);
    uint64_t n = 0;
    const std::string fault = live.read_recording(def.source, &is_recording, [&](const InspectedSample& s) {
      recorded.add(s);
      if (++n % 4096 == 0 && progress.due()) {
        progress.show("swarm_view: read " + std::to_string(n) + " samples, " + std::to_string(recorded.frames()) +
                      " views, of " + def.source);
      }
    });
    if (is_recording) *r = recorded.finish(def.source, fault);
    return;
  }
  r->header = reader.header();
  r->shape = reader.shape();
  r->timeline = Timeline(size_t(def.memory_mb) << 20);
  util::ProgressLine progress(def.quiet);
  r->fault = r->timeline.read(reader, r->header.experiment().output().window(), [&](uint64_t n) {
    if (progress.due()) progress.show("swarm_view: read " + std::to_string(n) + " frames of " + def.source);
  });
  if (r->timeline.stride() > 1) {
    err << "swarm_view: " << def.source << " holds more than --memory " << def.memory_mb
        << " MB of frames: every " << r->timeline.stride() << "th is shown\n";
  }
}

}  // namespace

std::string parse_serve(const std::vector<std::string>& args, const LiveReader& live, util::Flags* flags,
                        ServeDef* out) {
  std::vector<std::string> values = {"port", "bind", "color-by", "trail", "memory"};
  values.insert(values.end(), live.value_flags.begin(), live.value_flags.end());
  std::vector<std::string> bools = {"quiet"};
  bools.insert(bools.end(), live.bool_flags.begin(), live.bool_flags.end());
  *flags = util::Flags(values, bools);
  std::vector<const char*> argv = {"swarm_view"};
  for (const auto& a : args) argv.push_back(a.c_str());
  if (auto e = flags->parse(int(argv.size()), argv.data()); !e.empty()) return e;
  ServeDef d;
  if (flags->positional().size() > 1) return "takes one SOURCE (a run folder or its view file), or none with --domain";
  d.live = flags->positional().empty();
  if (!d.live) {
    d.source = flags->positional()[0];
    for (const auto& f : live.value_flags) {
      if (flags->has(f)) return "--" + f + " is for a live swarm (no SOURCE)";
    }
  }
  uint64_t n = 0;
  if (flags->has("port")) {
    if (!util::parse_u64(flags->get("port"), &n) || n > 65535) return "--port takes 0 to 65535 (0: any free port)";
    d.port = uint16_t(n);
  }
  if (flags->has("bind")) {
    d.bind = flags->get("bind");
    if (d.bind.empty() || d.bind.find_first_of(":, ") != std::string::npos) {
      return "--bind takes one IPv4 address (e.g. 0.0.0.0 for every interface)";
    }
  }
  if (flags->has("color-by") && !parse_colour_by(flags->get("color-by"), &d.colour_by)) {
    return "--color-by takes " + std::string(colour_by_names()) + ", not '" + flags->get("color-by") + "'";
  }
  if (flags->has("trail") && !util::parse_u64(flags->get("trail"), &d.trail)) {
    return "--trail takes ticks (a whole number; 0: none)";
  }
  if (flags->has("memory") && (!util::parse_u64(flags->get("memory"), &d.memory_mb) || d.memory_mb < 1)) {
    return "--memory takes megabytes (a whole number, at least 1)";
  }
  d.quiet = flags->has("quiet");
  *out = d;
  return "";
}

int serve(const ServeDef& def, const LiveReader& live, const util::Flags& flags, std::ostream& out,
          std::ostream& err) {
  Replay replay;
  std::unique_ptr<SampleSource> source;
  uint32_t domain = 0;
  std::unique_ptr<LiveArena> arena;
  std::unique_ptr<Viewer> viewer;
  if (def.live) {
    std::string why;
    source = live.open(flags, &domain, &why);
    if (!source) {
      err << "swarm_view: " << why << "\n";
      return 1;
    }
    arena = std::make_unique<LiveArena>(monitor::MetricsDef{}.window);
    viewer = std::make_unique<Viewer>(arena.get(), domain, def.colour_by, def.trail);
  } else {
    // Nothing at all there is a slip of the keyboard, not a file to show.
    std::error_code ec;
    if (!std::filesystem::exists(def.source, ec)) {
      err << "swarm_view: " << def.source << ": no such file or folder (a run folder or its view.pb.zst; "
          << "or a command: render, behaviour; --help)\n";
      return 2;
    }
    load(def, live, &replay, err);
    if (!replay.fault.empty()) err << "swarm_view: " << replay.fault << "\n";
    viewer = std::make_unique<Viewer>(&replay, def.colour_by, def.trail);
  }

  std::mutex mu;  // guards viewer (and arena, which it reads)
  std::condition_variable wake;
  bool news = false;
  WebServer server;
  WebServer::Handlers h;
  h.opened = [&](uint64_t id) {
    std::lock_guard<std::mutex> lock(mu);
    viewer->open(id);
    news = true;
    wake.notify_one();
  };
  h.message = [&](uint64_t id, std::string_view text) {
    std::lock_guard<std::mutex> lock(mu);
    viewer->command(id, text);  // a bad one is ignored: the page is ours
    news = true;
    wake.notify_one();
  };
  h.closed = [&](uint64_t id) {
    std::lock_guard<std::mutex> lock(mu);
    viewer->close(id);
  };
  if (auto e = server.start(def.bind, def.port, h); !e.empty()) {
    err << "swarm_view: " << e << "; choose another with --port\n";
    return 1;
  }
  out << "swarm_view: serving http://" << def.bind << ":" << server.port() << "/ ("
      << (def.live ? "the swarm on domain " + std::to_string(domain) : def.source) << "); Ctrl-C stops" << std::endl;

  auto last = std::chrono::steady_clock::now();
  while (!util::stop_requested()) {
    if (source) {
      // The reader's wait paces the loop; samples are taken as they come.
      const auto until = last + kPeriod;
      const int64_t wait_ns = std::max<int64_t>(
          0, std::chrono::duration_cast<std::chrono::nanoseconds>(until - std::chrono::steady_clock::now()).count());
      std::vector<InspectedSample> got;
      try {
        source->poll(wait_ns, [&](const InspectedSample& s) { got.push_back(s); });
      } catch (const std::exception& e) {
        err << "swarm_view: reading the swarm failed: " << e.what() << "\n";
        server.stop();
        return 1;
      }
      std::lock_guard<std::mutex> lock(mu);
      const int64_t now = util::wall_ns();
      for (const auto& s : got) arena->take(s, now);
    } else {
      std::unique_lock<std::mutex> lock(mu);
      wake.wait_until(lock, last + kPeriod, [&] { return news; });
    }
    const auto now = std::chrono::steady_clock::now();
    std::vector<Outgoing> sends;
    {
      std::lock_guard<std::mutex> lock(mu);
      news = false;
      sends = viewer->step(std::chrono::duration<double>(now - last).count(), util::wall_ns());
    }
    last = now;
    for (const auto& m : sends) server.send(m.client, m.text);  // a page gone is forgotten on its close
  }
  server.stop();
  return 0;
}

}  // namespace swarm::view
