#include "inspect/watch.h"

#include <map>

#include "inspect/overlay_file.h"
#include "inspect/print.h"
#include "inspect/recording.h"
#include "inspect/views.h"

namespace swarm::inspect {
namespace {

EchoPrinter::Form echo_form(const InspectOptions& o) {
  return o.json ? EchoPrinter::Form::kJson : o.csv ? EchoPrinter::Form::kCsv : EchoPrinter::Form::kText;
}

class Watch {
 public:
  Watch(const WatchDef& def, SampleSource& source, LoopClock& clock, std::ostream& out, std::ostream& err)
      : def_(def), o_(def.options), source_(source), clock_(clock), out_(out), err_(err),
        tty_(def.out_tty && !o_.json && !o_.csv), views_(def.topics, def.gossip_receivers), echo_(echo_form(o_)),
        t0_(clock.steady_ns()), last_view_(t0_) {
    // hz, bw: the busy topics in bursts (TopicRates), all on at the start.
    if ((o_.command == "hz" || o_.command == "bw") && o_.duty < 1) {
      for (const auto& t : def.topics) {
        if (busy_topic(t)) sampled_.push_back(t);
      }
    }
    for (const auto& t : sampled_) views_.rates.set_sampled(t);
  }

  int run(const std::atomic<bool>& stop);

 private:
  double since(int64_t t) const { return static_cast<double>(clock_.steady_ns() - t) / 1e9; }
  bool recording() const { return o_.command == "record"; }

  void on_sample(const InspectedSample& s) {
    swarm_seen_ = true;  // samples of the swarm's topics: a swarm is there
    if (views_.on_sample(s, since(t0_))) {
      err_ << "swarm_inspect: " << s.topic << ": a sample fails the swarm's checks: " << s.why << "\n";
    }
    if (recording() && record_error_.empty()) {
      record_error_ = recording_.write(s.topic, s.source_ns, s.received_ns, s.cdr);
      ++recorded_[s.topic];
    }
    if (o_.command == "echo") echo(s);
  }

  void echo(const InspectedSample& s) {
    if (o_.count && echoed_ >= o_.count) return;
    if (o_.robot >= 0 && robot_of(s) != o_.robot) return;
    Json j = to_json(s, o_.genes);
    if (!o_.fields.empty()) {
      Json some = Json::object();
      for (const auto& f : o_.fields) some[f] = pick(j, f);
      j = std::move(some);
    }
    ++echoed_;
    echo_.print(out_, s.topic, j);
  }

  // A participant that says it is of the swarm (another inspector is not).
  bool swarm_there() {
    for (const auto& p : source_.participants()) {
      if (p.swarm && p.identity.role != "inspect") return true;
    }
    return false;
  }

  // The busy topics' readers exist only within the bursts.
  void switch_bursts(double now) {
    if (sampled_.empty() || bursts_.on(now) == burst_on_) return;
    burst_on_ = !burst_on_;
    for (const auto& t : sampled_) {
      source_.listen(t, burst_on_);
      if (!burst_on_) views_.rates.pause(t);
    }
  }

  // Nothing lost on a fault: what was taken is on disk after each poll.
  bool flush_recording() {
    if (record_error_.empty()) record_error_ = recording_.flush();
    if (record_error_.empty()) return true;
    err_ << "swarm_inspect: " << record_error_ << "\n";
    return false;
  }

  void report_recording() {
    err_ << (def_.err_tty ? "\r" : "") << "swarm_inspect: recorded " << recording_.samples() << " samples to "
         << o_.file << " in " << num("%.1f", since(t0_)) << " s:";
    for (const auto& [t, n] : recorded_) err_ << " " << t << " " << n;
    err_ << "\n";
    if (o_.json) {
      Json j{{"file", o_.file}, {"samples", recording_.samples()}, {"topics", Json(recorded_)}};
      out_ << j.dump() << "\n";
    }
  }

  void show(bool final_view) {
    const double now = since(t0_);
    const std::string text = render_view(o_, views_, source_.participants(), source_.endpoints(), now);
    if (final_view && o_.command == "gossip" && (!o_.dot.empty() || !o_.png.empty())) {
      if (auto why = write_overlay(views_, o_.dot, o_.png); !why.empty()) err_ << "swarm_inspect: " << why << "\n";
    }
    if (tty_ && !final_view) out_ << "\033[H\033[2J";
    if (!o_.json && o_.seconds == 0) out_ << "swarm_inspect " << o_.command << " (" << num("%.0f", now) << " s)\n";
    out_ << text << std::flush;
  }

  const WatchDef& def_;
  const InspectOptions& o_;
  SampleSource& source_;
  LoopClock& clock_;
  std::ostream &out_, &err_;
  const bool tty_;
  Views views_;
  EchoPrinter echo_;
  const int64_t t0_;
  int64_t last_view_;
  std::vector<std::string> sampled_;  // read in bursts
  const Bursts bursts_{10.0 * o_.duty, 10.0};
  bool burst_on_ = true;
  bool swarm_seen_ = false;
  uint64_t echoed_ = 0;
  RecordWriter recording_;
  std::map<std::string, uint64_t> recorded_;
  std::string record_error_;
};

int Watch::run(const std::atomic<bool>& stop) {
  if (recording()) {
    if (auto why = recording_.open(o_.file, def_.domain, clock_.wall_ns(), def_.topics); !why.empty()) {
      err_ << "swarm_inspect: " << why << "\n";
      return 1;
    }
  }
  // A swarm is there once a participant says so; without one after the
  // watch (or 10 s), we say so rather than print empty tables.
  const double give_up = o_.seconds > 0 ? o_.seconds : kNoSwarmAfterS;
  const auto take = [this](const InspectedSample& s) { on_sample(s); };
  while (!stop.load(std::memory_order_relaxed)) {
    const double now = since(t0_);
    if (o_.seconds > 0 && now >= o_.seconds) break;
    if (!swarm_seen_) {
      swarm_seen_ = swarm_there();
      if (!swarm_seen_ && now >= give_up) break;
    }
    switch_bursts(now);
    source_.poll(kWatchPollNs, take);
    if (recording()) {
      if (!flush_recording()) return 1;
      if (since(last_view_) >= 1.0 && def_.err_tty) {
        last_view_ = clock_.steady_ns();
        err_ << "\rrecorded " << recording_.samples() << " samples" << std::flush;
      }
    } else if (o_.command == "echo") {
      out_ << std::flush;
      if (o_.count && echoed_ >= o_.count) break;
    } else if (o_.seconds == 0 && swarm_seen_ && since(last_view_) >= 1.0) {
      last_view_ = clock_.steady_ns();
      show(false);
    }
  }
  if (!swarm_seen_) {
    err_ << "swarm_inspect: no swarm on domain " << def_.domain << " (no participant of the swarm after "
         << num("%.0f", give_up) << " s)\n";
    return 1;
  }
  if (recording()) {
    source_.poll(0, take);  // what came with the stop
    if (!flush_recording()) return 1;
    report_recording();
  } else if (o_.command != "echo") {
    show(true);
  }
  return 0;
}

}  // namespace

int watch(const WatchDef& def, SampleSource& source, LoopClock& clock, const std::atomic<bool>& stop,
          std::ostream& out, std::ostream& err) {
  return Watch(def, source, clock, out, err).run(stop);
}

}  // namespace swarm::inspect
