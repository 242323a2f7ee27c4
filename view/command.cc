#include "view/command.h"

#include <cmath>
#include <ostream>

#include "util/flags.h"
#include "util/stop.h"
#include "util/text.h"

namespace swarm::view {

const char* const kUsage = R"(usage: swarm_view SOURCE [--port P] [--bind ADDR] [--color-by Q] [--trail TICKS]
                  [--memory MB] [--quiet]
       swarm_view [--domain N] [network flags] [--port P] [--bind ADDR] ...
       swarm_view render SOURCE (--png FILE [--tick T] | --mp4 FILE [--from T] [--to T]
                       [--fps F] [--speed X]) [--size WxH] [--color-by Q] [--trail TICKS]
                       [--robot I] [--quiet]
       swarm_view behaviour SOURCE [--window TICKS]

Without a command, serves the arena to a browser: open the address it
prints (http://127.0.0.1:8080/ by default). SOURCE (a run folder or its
view.pb.zst, or a recording of swarm_inspect record) is replayed, with play,
pause, step, speed 0.25x-64x (1x: 10 frames a second), a timeline and a jump
to a tick; with no SOURCE it shows
the live swarm on --domain N (passive best-effort readers of swarm_view and
swarm_robot_stats; the world's --view-hz sets the rate), and says when it
is waiting for a swarm or the swarm has ended.

  --port P       the HTTP port (default 8080; 0: any free one, printed)
  --bind ADDR    the address to listen on (default 127.0.0.1: this host
                 only; 0.0.0.0 shows it to the network)
  --memory MB    a replay's frames held (default 1024); a longer file shows
                 every 2nd, 4th, ... frame, and says so
  --domain N, --dds-config FILE, --multicast, --secure DIR, --run NAME:
                 as for swarm_inspect (the swarm's network; without --run,
                 every run on the domain)

render draws a one-process run's arena (its view file: output { view_every: N },
swarm_run --view-every N) without a display: cairo draws, ffmpeg encodes.
SOURCE is the run folder or its view.pb.zst.

  --png FILE     one picture: the frame at --tick T (default: the last; a
                 tick between frames draws the one before, and says so)
  --mp4 FILE     a video of the frames in ticks --from .. --to (default: all),
                 H.264 at --fps F (default 30); --speed X shows every X-th
                 frame of the file (default 1; 0.25: each frame 4 times)
  --size WxH     the picture in pixels (default 1280x720; even for --mp4)
  --color-by Q   what a robot's colour says: tau (default, log scale over the
                 run's tau range), fitness (of its last evaluation), lineage
                 (its genome's root ancestor) or collision (in the last step)
  --trail TICKS  each robot's path over the last TICKS ticks (default 2000;
                 0: none)
  --robot I      draw robot I's sensors: proximity rays (orange) to what
                 they hit, plant rays (green, dashed), the plant it smells
                 (purple, dashed), and its numbers under the arena
  --quiet        no progress lines (one every 10 s on long videos)
  --help         this text

behaviour SOURCE measures, per window of consecutive frames (a view span,
or a season within one), what the paper says evolved foraging looks like:
the share of time driving forwards, collisions and plants per robot-tick,
the mean distance to the nearest interior wall, the share of time within 4
diameters of a plant, and how well headings point at the smelled plant
(mean cosine; 0: not at all). --window TICKS cuts windows TICKS long.
docs/view.md, "swarm_view behaviour".

Exit status: 0 written, 1 the file or ffmpeg failed, 2 bad arguments or a
tick range the file does not hold, 130 stopped (Ctrl-C; no file is left).
docs/view.md says what is drawn and how.
)";

namespace {

bool parse_size(const std::string& s, int* w, int* h) {
  const auto x = s.find('x');
  uint64_t a = 0, b = 0;
  if (x == std::string::npos || !util::parse_u64(s.substr(0, x), &a) || !util::parse_u64(s.substr(x + 1), &b)) {
    return false;
  }
  if (a < 64 || b < 64 || a > 7680 || b > 4320) return false;
  *w = int(a);
  *h = int(b);
  return true;
}

bool parse_positive(const std::string& s, double* out) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !(v > 0) || !std::isfinite(v)) return false;
    *out = v;
    return true;
  } catch (...) {
    return false;
  }
}

}  // namespace

std::string parse_render(const std::vector<std::string>& args, RenderDef* out) {
  util::Flags flags({"png", "mp4", "tick", "from", "to", "fps", "speed", "size", "color-by", "trail", "robot"},
                    {"quiet"});
  std::vector<const char*> argv = {"render"};
  for (const auto& a : args) argv.push_back(a.c_str());
  if (auto e = flags.parse(int(argv.size()), argv.data()); !e.empty()) return e;
  if (flags.positional().size() != 1) return "render takes one SOURCE (a run folder or its view file)";
  RenderDef d;
  d.source = flags.positional()[0];
  d.png = flags.get("png");
  d.mp4 = flags.get("mp4");
  if (d.png.empty() == d.mp4.empty()) return "render makes one of --png FILE or --mp4 FILE";
  if (!d.png.empty() && (flags.has("from") || flags.has("to") || flags.has("fps") || flags.has("speed"))) {
    return "--from, --to, --fps and --speed are for --mp4 (--png draws one --tick)";
  }
  if (!d.mp4.empty() && flags.has("tick")) return "--tick is for --png (--mp4 draws --from .. --to)";
  uint64_t n = 0;
  auto ticks = [&](const char* name, uint64_t* v) {
    if (!flags.has(name)) return true;
    return util::parse_u64(flags.get(name), v);
  };
  if (!ticks("tick", &d.tick)) return "--tick takes a tick (a whole number)";
  if (!ticks("from", &d.from)) return "--from takes a tick (a whole number)";
  if (!ticks("to", &d.to)) return "--to takes a tick (a whole number)";
  if (d.from > d.to) return "--from is after --to";
  if (!ticks("trail", &d.trail_ticks)) return "--trail takes ticks (a whole number; 0: no trails)";
  if (flags.has("fps")) {
    if (!util::parse_u64(flags.get("fps"), &n) || n < 1 || n > 120) return "--fps takes 1 to 120";
    d.fps = int(n);
  }
  if (flags.has("speed") && (!parse_positive(flags.get("speed"), &d.speed) || d.speed > 1e6)) {
    return "--speed takes a number above 0 (file frames per video frame)";
  }
  if (flags.has("size") && !parse_size(flags.get("size"), &d.width, &d.height)) {
    return "--size takes WxH in pixels, 64x64 to 7680x4320 (e.g. 1280x720)";
  }
  if (flags.has("color-by") && !parse_colour_by(flags.get("color-by"), &d.colour_by)) {
    return "--color-by takes " + std::string(colour_by_names()) + ", not '" + flags.get("color-by") + "'";
  }
  if (flags.has("robot")) {
    if (!util::parse_u64(flags.get("robot"), &n) || n > 100000) return "--robot takes a robot id";
    d.selected = int(n);
  }
  d.quiet = flags.has("quiet");
  *out = d;
  return "";
}

int view_main(int argc, const char* const* argv, const LiveReader& live, std::ostream& out, std::ostream& err) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    err << kUsage;
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    out << kUsage;
    return 0;
  }
  if (args[0] == "behaviour") {
    util::Flags flags({"window"}, {});
    std::vector<const char*> argv2 = {"behaviour"};
    for (size_t i = 1; i < args.size(); ++i) argv2.push_back(args[i].c_str());
    if (auto e = flags.parse(int(argv2.size()), argv2.data()); !e.empty()) {
      err << "swarm_view behaviour: " << e << "\n";
      return 2;
    }
    if (flags.help()) {
      out << kUsage;
      return 0;
    }
    uint64_t window = 0;
    if (flags.has("window") && !util::parse_u64(flags.get("window"), &window)) {
      err << "swarm_view behaviour: --window takes ticks (a whole number; 0: windows as long as the spans)\n";
      return 2;
    }
    if (flags.positional().size() != 1) {
      err << "swarm_view behaviour: takes one SOURCE (a run folder or its view file)\n";
      return 2;
    }
    util::install_stop_handlers();
    return behaviour(flags.positional()[0], window, out, err);
  }
  if (args[0] != "render") {
    for (const auto& a : args) {
      if (a == "--help" || a == "-h") {
        out << kUsage;
        return 0;
      }
    }
    util::Flags flags({}, {});
    ServeDef def;
    if (auto e = parse_serve(args, live, &flags, &def); !e.empty()) {
      err << "swarm_view: " << e << " (see --help)\n";
      return 2;
    }
    util::install_stop_handlers();
    return serve(def, live, flags, out, err);
  }
  args.erase(args.begin());
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    }
  }
  RenderDef def;
  if (auto e = parse_render(args, &def); !e.empty()) {
    err << "swarm_view render: " << e << "\n";
    return 2;
  }
  util::install_stop_handlers();
  return render(def, out, err);
}

}  // namespace swarm::view
