#include "dds/dds_topics.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/messages.h"
#include "dds/dds_convert.h"
#include "swarm_dds.h"

namespace swarm::dds {
namespace {

// Generous bounds: the inspector shows a swarm of any size, and flags
// what no swarm of ours would send rather than refusing to look.
constexpr uint32_t kMaxRobots = 1u << 16;
constexpr GossipLimits kInspectLimits{1024, 64, 1u << 16};

// The wire sample, decoded by Cyclone, then through the swarm's checks.
template <class W, class F>
void decode(const ddsi_serdata* sd, const dds_topic_descriptor_t* desc, InspectedSample* out,
            F&& convert) {
  W w;
  std::memset(&w, 0, sizeof w);
  if (!ddsi_serdata_to_sample(sd, &w, nullptr, nullptr)) {
    out->why = "the serialized sample does not decode";
    return;
  }
  out->why = convert(w, &out->message);
  if (!out->why.empty()) out->message = std::monostate{};
  dds_sample_free(&w, desc, DDS_FREE_CONTENTS);
}

}  // namespace

const ddsi_sertype* sertype_of(const Entity& participant, const TopicDef& td, Entity* probe_topic) {
  // A topic of its own, which no watcher reads (a watcher of every run
  // reads every partition, so a partition alone would not hide the zero
  // sample): Cyclone interns a type once per domain, so the probe's type
  // is the swarm topic's.
  const std::string probe = "swarm_inspect_probe_" + std::to_string(getpid());
  *probe_topic = create_topic(participant, td.desc, probe + "_" + td.name, nullptr);
  Qos probe_q;
  probe_q.partition(probe);
  Entity ppub = create_publisher(participant, &probe_q);
  Entity psub = create_subscriber(participant, &probe_q);
  Qos rq;
  rq.reliable().keep_last(1);
  Entity pw = create_writer(ppub, *probe_topic, rq);
  Entity pr = create_reader(psub, *probe_topic, rq);
  std::vector<unsigned char> zero(td.desc->m_size, 0);
  check(dds_write(pw.get(), zero.data()), "dds_write(probe)");
  ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  const dds_return_t n = dds_takecdr(pr.get(), &sd, 1, &info, 0);
  if (n != 1 || !sd) throw DdsError(std::string("dds_takecdr(probe ") + td.name + ")", n < 0 ? n : DDS_RETCODE_ERROR);
  const ddsi_sertype* type = sd->type;
  ddsi_serdata_unref(sd);
  return type;
}

const std::vector<TopicDef>& topic_defs() {
  static const std::vector<TopicDef> defs = {
      {"swarm_frame", &swarm_dds_Frame_desc, false, false},
      {"swarm_motor", &swarm_dds_Motor_desc, false, true},
      {"swarm_status", &swarm_dds_WorldStatus_desc, false, false},
      {"swarm_control", &swarm_dds_WorldStatus_desc, false, false},
      {"swarm_report", &swarm_dds_EvaluationReport_desc, false, true},
      {"swarm_robot_stats", &swarm_dds_RobotStats_desc, false, true},
      {"swarm_lockstep", &swarm_dds_LockstepWindow_desc, false, false},
      {"swarm_join", &swarm_dds_Join_desc, false, true},
      {"swarm_join_reply", &swarm_dds_JoinReply_desc, false, false},
      {"swarm_gossip", &swarm_dds_Gossip_desc, true, false},
      {"swarm_view", &swarm_dds_ArenaView_desc, false, false},
  };
  return defs;
}

const std::vector<std::string>& swarm_topics() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& t : topic_defs()) v.push_back(t.name);
    return v;
  }();
  return names;
}

bool is_radio_topic(const std::string& topic) { return topic == "swarm_gossip"; }

const TopicDef* find_topic(const std::string& name) {
  for (const auto& t : topic_defs()) {
    if (name == t.name) return &t;
  }
  throw std::invalid_argument("unknown topic " + name);
}

void decode_sample(const TopicDef& t, const ddsi_serdata* sd, InspectedSample* out) {
  const std::string topic = t.name;
  const dds_topic_descriptor_t* desc = t.desc;
  if (topic == "swarm_frame") {
    decode<swarm_dds_Frame>(sd, desc, out, [](const swarm_dds_Frame& w, Decoded* m) {
      if (w.robots > kMaxRobots) return std::string("frame for ") + std::to_string(w.robots) + " robots";
      Frame f;
      auto why = from_wire(w, w.robots, &f);
      *m = std::move(f);
      return why;
    });
  } else if (topic == "swarm_motor") {
    decode<swarm_dds_Motor>(sd, desc, out, [](const swarm_dds_Motor& w, Decoded* m) {
      MotorCommand c;
      auto why = from_wire(w, &c);
      *m = c;
      return why;
    });
  } else if (topic == "swarm_status" || topic == "swarm_control") {
    decode<swarm_dds_WorldStatus>(sd, desc, out, [](const swarm_dds_WorldStatus& w, Decoded* m) {
      WorldStatus s;
      auto why = from_wire(w, &s);
      *m = s;
      return why;
    });
  } else if (topic == "swarm_report") {
    decode<swarm_dds_EvaluationReport>(sd, desc, out, [](const swarm_dds_EvaluationReport& w, Decoded* m) {
      EvaluationReport r;
      auto why = from_wire(w, kMaxRobots, &r);
      *m = std::move(r);
      return why;
    });
  } else if (topic == "swarm_robot_stats") {
    decode<swarm_dds_RobotStats>(sd, desc, out, [](const swarm_dds_RobotStats& w, Decoded* m) {
      RobotStats s;
      auto why = from_wire(w, kMaxRobots, &s);
      *m = std::move(s);
      return why;
    });
  } else if (topic == "swarm_lockstep") {
    decode<swarm_dds_LockstepWindow>(sd, desc, out, [](const swarm_dds_LockstepWindow& w, Decoded* m) {
      LockstepWindow l;
      auto why = from_wire(w, kMaxRobots, &l);
      *m = std::move(l);
      return why;
    });
  } else if (topic == "swarm_join") {
    decode<swarm_dds_Join>(sd, desc, out, [](const swarm_dds_Join& w, Decoded* m) {
      // The inspector does not know the swarm's size: any id passes.
      JoinSample j;
      auto why = from_wire(w, kAnyRobotId, &j);
      *m = j;
      return why;
    });
  } else if (topic == "swarm_join_reply") {
    decode<swarm_dds_JoinReply>(sd, desc, out, [](const swarm_dds_JoinReply& w, Decoded* m) {
      JoinSample j;
      auto why = from_wire(w, &j);
      *m = j;
      return why;
    });
  } else if (topic == "swarm_view") {
    decode<swarm_dds_ArenaView>(sd, desc, out, [](const swarm_dds_ArenaView& w, Decoded* m) {
      ArenaView v;
      auto why = from_wire(w, kMaxRobots, &v);
      *m = std::move(v);
      return why;
    });
  } else if (topic == "swarm_gossip") {
    decode<swarm_dds_Gossip>(sd, desc, out, [](const swarm_dds_Gossip& w, Decoded* m) {
      GossipSample g;
      auto why = from_wire(w, kInspectLimits, &g.msg);
      g.incarnation = w.incarnation;
      g.seq = w.seq;
      g.sent_ns = w.sent_ns;
      *m = std::move(g);
      return why;
    });
  }
}

}  // namespace swarm::dds
