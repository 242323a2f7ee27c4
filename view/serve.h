#pragma once
// swarm_view SOURCE | --domain D: the arena in the browser. Serves the page
// (view/page/) and streams to each page over its WebSocket what it asks to
// see (view/page_messages.h): a replay of a view file, held in memory
// (view/timeline.h) and played per page (view/playback.h), or a live swarm
// read by a passive reader (view/live.h) that the program hands in, so
// that this library holds no DDS.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "core/sample_source.h"
#include "util/flags.h"
#include "view/colour.h"

namespace swarm::view {

struct ServeDef {
  std::string source;  // a run folder, its view file, or a recording; empty when live
  bool live = false;  // no SOURCE: the swarm on --domain
  std::string bind = "127.0.0.1";
  uint16_t port = 8080;  // 0: any free port (the line printed says which)
  ColourBy colour_by = ColourBy::kTau;
  uint64_t trail = 2000;
  uint64_t memory_mb = 1024;  // a replay's frames; more are thinned (view/timeline.h)
  bool quiet = false;
};

// How the program reads a live swarm: its flags (the network's,
// dds/network_flags.h) and the passive reader of swarm_view and
// swarm_robot_stats it opens from them (null with *why set).
struct LiveReader {
  std::vector<std::string> value_flags, bool_flags;
  std::function<std::unique_ptr<SampleSource>(const util::Flags& flags, uint32_t* domain, std::string* why)> open;
  // Reads the recording (swarm_inspect record) at `path`, handing each
  // sample, decoded, to `each`: "" read whole, else why it stopped.
  // *is_recording false (nothing read) for a file that is no recording.
  std::function<std::string(const std::string& path, bool* is_recording,
                            const std::function<void(const InspectedSample&)>& each)>
      read_recording;
};

// Reads the flags of `swarm_view [SOURCE]` into *out (the live reader's
// into *flags): "" or a message naming the flag.
std::string parse_serve(const std::vector<std::string>& args, const LiveReader& live, util::Flags* flags,
                        ServeDef* out);

// Serves until SIGINT/SIGTERM (util/stop.h). Prints "swarm_view: serving
// http://ADDR:PORT/" on `out` once listening. Exit status 0 (stopped), 1
// (cannot listen, or the swarm's reader failed), 2 (no SOURCE there). A
// SOURCE that is there but no view file is served: the page says why.
int serve(const ServeDef& def, const LiveReader& live, const util::Flags& flags, std::ostream& out,
          std::ostream& err);

}  // namespace swarm::view
