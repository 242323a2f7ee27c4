#pragma once
// What swarm_view's server says to each page, without the sockets: the
// pages that are open, each with what it wants shown (colour, trail,
// selection) and, in a replay, where it is (view/playback.h); step() turns
// time passed and the source's news into the messages to send
// (view/page_messages.h). The server (view/serve.h) calls it under one lock.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/arena_view.h"
#include "view.pb.h"
#include "view/live.h"
#include "view/page_messages.h"
#include "view/playback.h"
#include "view/timeline.h"
#include "view/trails.h"

namespace swarm::view {

struct Outgoing {
  uint64_t client = 0;
  std::string text;
};

struct Replay {
  std::string source;  // the file, as the user named it
  proto::ViewHeader header;
  ArenaShape shape;
  Timeline timeline{size_t(1) << 30};  // swarm_view --memory's default
  std::string fault;  // why the file could not be read (whole), or ""
};

class Viewer {
 public:
  // At most this many page frames a second.
  static constexpr double kMaxFps = 30;
  static constexpr size_t kSeriesPoints = 600;

  // A replay; `replay` outlives the viewer.
  Viewer(const Replay* replay, ColourBy colour_by, uint64_t trail);
  // A live swarm on `domain`; `arena` outlives the viewer.
  Viewer(const LiveArena* arena, uint32_t domain, ColourBy colour_by, uint64_t trail);

  void open(uint64_t client);
  void close(uint64_t client);
  // Queues a page's command; "" or why it is none (it is then ignored).
  std::string command(uint64_t client, std::string_view text);
  // Applies the commands, moves each replay on by `seconds`, and returns
  // what each page is to be sent now.
  std::vector<Outgoing> step(double seconds, int64_t now_ns);
  size_t clients() const { return pages_.size(); }

 private:
  struct Page {
    Show show;
    std::optional<Playback> playback;
    std::vector<Command> commands;
    bool hello_sent = false, frame_due = true;
    std::string status_sent;  // the last status message, to send a change only
    uint64_t version_sent = 0, shape_sent = 0, series_sent = 0;
    double since_series = 0;  // seconds since the replay's series was sent
    bool series_due = true;     // a jump: the curves at once
    size_t series_index = size_t(-1);
    ColourScale scale;  // live fitness: a range that only grows
    std::unique_ptr<Trails> trails;  // live
  };

  void apply(Page& p, const Command& c);
  void step_replay(uint64_t id, Page& p, double seconds, std::vector<Outgoing>* out);
  void step_live(uint64_t id, Page& p, int64_t now_ns, std::vector<Outgoing>* out);
  Hello hello() const;
  ColourScale replay_scale(ColourBy by) const;

  const Replay* replay_ = nullptr;
  const LiveArena* arena_ = nullptr;
  uint32_t domain_ = 0;
  ColourBy colour_by_;
  uint64_t trail_;
  double fitness_hi_ = 0;  // a replay's fitness scale: the whole file's
  std::map<uint64_t, Page> pages_;
};

}  // namespace swarm::view
