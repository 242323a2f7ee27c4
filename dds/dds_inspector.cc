#include "dds/dds_inspector.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <cstring>
#include <map>

#include "core/run_partition.h"
#include "dds/dds_bus.h"
#include "dds/dds_radio.h"
#include "dds/dds_topics.h"
#include "dds/sender_of.h"
#include "util/wall_clock.h"

namespace swarm::dds {
namespace {

std::string guid_text(const dds_guid_t& g) {
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (int i = 0; i < 16; ++i) {
    if (i == 4 || i == 8 || i == 12) s += ':';
    s += hex[g.v[i] >> 4];
    s += hex[g.v[i] & 15];
  }
  return s;
}

}  // namespace

struct DdsInspector::Impl {
  struct Reader {
    std::string topic;
    const TopicDef* def = nullptr;
    Entity topic_entity, subscriber, reader;  // reader and subscriber only while listening
    int attached = -1;                        // its waitset condition
  };
  struct Side {
    uint32_t domain = 0;
    std::shared_ptr<Entity> dom;
    Entity participant;
    dds_guid_t guid{};
    Entity participants, publications, subscriptions;  // built-in topic readers
    std::unique_ptr<WaitSet> waitset;
  };
  Side body, radio;
  bool keep_cdr = false;
  SenderOf sender_of;  // the robot each writer's partition names
  // What discovery has told so far, by GUID (built-in samples are taken).
  std::map<std::string, ParticipantInfo> participants_seen;
  std::map<std::string, EndpointInfo> endpoints_seen;
  std::vector<Reader> readers;  // declared after the sides: deleted first
  std::map<std::string, const Side*> side_of;

  bool reliable = false;
  std::string run;  // the swarm's run name (core/run_partition.h)
  uint32_t gossip_receivers = 0;
  uint32_t gossip_groups = 0;

  Side& side(const TopicDef& t) { return t.radio ? radio : body; }

  void start(Reader& r) {
    Side& s = side(*r.def);
    Qos sq;
    // Gossip is addressed (a partition per robot or per group of robots,
    // dds/dds_radio.h): every robot's, or the first few robots'.
    // Without --run, every run's on the domain (core/run_partition.h).
    if (r.def->radio) {
      sq.partitions(watched_partitions(run, gossip_partitions(gossip_receivers, gossip_groups)));
    } else {
      sq.partitions(watched_body_partitions(run));
    }
    r.subscriber = create_subscriber(s.participant, &sq);
    Qos rq;
    if (reliable && !r.def->radio) {
      rq.reliable().keep_last(256).volatile_durability();
    } else {
      rq.best_effort().keep_last(256).volatile_durability();
    }
    r.reader = create_reader(r.subscriber, r.topic_entity, rq);
    r.attached = s.waitset->attach_reader(r.reader);
  }
  // Our reader gone, the swarm's writers stop sending to it.
  void stop(Reader& r) {
    side(*r.def).waitset->detach(r.attached);
    r.attached = -1;
    r.reader.reset();
    r.subscriber.reset();
  }

  void open(Side& s, uint32_t domain, const std::string& xml, const NetworkDef::Security& security) {
    s.domain = domain;
    s.dom = acquire_domain(domain, xml);
    Qos pq;
    pq.user_data(format_identity(this_process("inspect")));
    for (const auto& [name, value] : security_properties(security)) pq.property(name, value);
    s.participant = create_participant(domain, &pq);
    check(dds_get_guid(s.participant.get(), &s.guid), "dds_get_guid");
    const auto builtin = [&](dds_entity_t topic, const char* what) {
      return Entity(check(dds_create_reader(s.participant.get(), topic, nullptr, nullptr), what));
    };
    s.participants = builtin(DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, "dds_create_reader(DCPSParticipant)");
    s.publications = builtin(DDS_BUILTIN_TOPIC_DCPSPUBLICATION, "dds_create_reader(DCPSPublication)");
    s.subscriptions = builtin(DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, "dds_create_reader(DCPSSubscription)");
    s.waitset = std::make_unique<WaitSet>(s.participant);
  }
};

DdsInspector::DdsInspector(const InspectDef& def) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.keep_cdr = def.keep_cdr;
  m.open(m.body, body_domain(def.domain), domain_config(body_domain(def.domain), def.net), def.net.security);
  m.open(m.radio, radio_domain(def.domain),
         domain_config(radio_domain(def.domain), radio_network(def.net)), def.net.security);
  m.reliable = def.reliable;
  m.run = def.net.run;
  m.gossip_receivers = def.gossip_receivers;
  m.gossip_groups = def.gossip_groups;
  for (const std::string& name : def.topics) {
    const TopicDef* td = find_topic(name);
    Impl::Reader r;
    r.topic = name;
    r.def = td;
    Qos tq;
    tq.reliable().volatile_durability();
    if (td->radio) tq.best_effort();
    r.topic_entity = create_topic(m.side(*td).participant, td->desc, name, &tq);
    m.readers.push_back(std::move(r));
    m.start(m.readers.back());
  }
}

bool DdsInspector::listen(const std::string& topic, bool on) {
  for (Impl::Reader& r : impl_->readers) {
    if (r.topic != topic) continue;
    if (on && !r.reader) impl_->start(r);
    if (!on && r.reader) impl_->stop(r);
    return true;
  }
  return false;
}

DdsInspector::~DdsInspector() = default;

namespace {

// The robot a sample of a robot's topic speaks for (a gossip's sender);
// kNamesNoRobot for the others, and for a join asking any free id.
uint32_t speaker_of(const Decoded& d) {
  if (const auto* m = std::get_if<MotorCommand>(&d)) return m->robot_id;
  if (const auto* r = std::get_if<EvaluationReport>(&d)) return r->robot_id;
  if (const auto* j = std::get_if<JoinSample>(&d)) return j->robot_id == kAnyRobotId ? kNamesNoRobot : j->robot_id;
  if (const auto* st = std::get_if<RobotStats>(&d)) return st->robot_id;
  if (const auto* g = std::get_if<GossipSample>(&d)) return g->msg.sender;
  return kNamesNoRobot;
}

// Takes every sample of a built-in topic reader: a live one is handed to
// `alive`, the key of one whose instance is gone (the participant or
// endpoint left) to `gone`. Taking, not reading: a read returns the same
// samples again and again.
template <class T, class Alive, class Gone>
void drain_builtin(dds_entity_t reader, const char* what, Alive&& alive, Gone&& gone) {
  constexpr int kBatch = 64;
  for (;;) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n < 0) throw DdsError(what, n);
    for (dds_return_t i = 0; i < n; ++i) {
      const T& s = *static_cast<const T*>(samples[i]);
      if (infos[i].instance_state != DDS_IST_ALIVE) {
        gone(s.key);
      } else if (infos[i].valid_data) {
        alive(s);
      }
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n < kBatch) return;
  }
}

}  // namespace

std::vector<ParticipantInfo> DdsInspector::participants() {
  for (Impl::Side* s : {&impl_->body, &impl_->radio}) {
    drain_builtin<dds_builtintopic_participant_t>(
        s->participants.get(), "dds_take(DCPSParticipant)",
        [&](const dds_builtintopic_participant_t& p) {
          if (std::memcmp(p.key.v, s->guid.v, 16) == 0) return;
          ParticipantInfo info;
          info.domain = s->domain;
          info.guid = guid_text(p.key);
          void* ud = nullptr;
          size_t n = 0;
          if (p.qos && dds_qget_userdata(p.qos, &ud, &n) && ud) {
            const std::string text(static_cast<const char*>(ud), n);
            info.swarm = parse_identity(text, &info.identity);
            dds_free(ud);
          }
          impl_->participants_seen[info.guid] = std::move(info);
        },
        [&](const dds_guid_t& g) { impl_->participants_seen.erase(guid_text(g)); });
  }
  std::vector<ParticipantInfo> out;
  for (const auto& [guid, p] : impl_->participants_seen) {
    if (p.swarm && p.identity.role == "inspect") continue;  // another inspector's
    out.push_back(p);
  }
  return out;
}

std::vector<EndpointInfo> DdsInspector::endpoints() {
  for (Impl::Side* s : {&impl_->body, &impl_->radio}) {
    for (bool writer : {true, false}) {
      drain_builtin<dds_builtintopic_endpoint_t>(
          (writer ? s->publications : s->subscriptions).get(), "dds_take(DCPSPublication/Subscription)",
          [&](const dds_builtintopic_endpoint_t& e) {
            if (std::memcmp(e.participant_key.v, s->guid.v, 16) == 0) return;
            EndpointInfo info;
            info.domain = s->domain;
            info.writer = writer;
            info.guid = guid_text(e.key);
            info.participant_guid = guid_text(e.participant_key);
            info.topic = e.topic_name ? e.topic_name : "";
            info.type = e.type_name ? e.type_name : "";
            if (e.qos) {
              dds_reliability_kind_t rk;
              dds_duration_t blocking;
              if (dds_qget_reliability(e.qos, &rk, &blocking)) info.reliable = rk == DDS_RELIABILITY_RELIABLE;
              dds_durability_kind_t dk;
              if (dds_qget_durability(e.qos, &dk)) info.transient_local = dk != DDS_DURABILITY_VOLATILE;
              dds_history_kind_t hk;
              int32_t depth = 0;
              if (dds_qget_history(e.qos, &hk, &depth)) {
                info.keep_all = hk == DDS_HISTORY_KEEP_ALL;
                info.depth = depth;
              }
              uint32_t np = 0;
              char** ps = nullptr;
              if (dds_qget_partition(e.qos, &np, &ps)) {
                for (uint32_t i = 0; i < np; ++i) {
                  info.partitions.emplace_back(ps[i]);
                  dds_free(ps[i]);
                }
                dds_free(ps);
              }
            }
            impl_->endpoints_seen[info.guid] = std::move(info);
          },
          [&](const dds_guid_t& g) { impl_->endpoints_seen.erase(guid_text(g)); });
    }
  }
  std::vector<EndpointInfo> out;
  for (const auto& [guid, e] : impl_->endpoints_seen) out.push_back(e);
  return out;
}

int DdsInspector::poll(int64_t timeout_ns, const std::function<void(const InspectedSample&)>& f) {
  Impl& m = *impl_;
  // One waitset per domain; the body carries a frame every tick, so waiting
  // on it alone still lets the radio's samples out within `timeout_ns`.
  m.body.waitset->wait(timeout_ns);
  int total = 0;
  for (Impl::Reader& r : m.readers) {
    if (!r.reader) continue;  // not listening
    constexpr int kBatch = 64;
    for (;;) {
      ddsi_serdata* sds[kBatch];
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_takecdr(r.reader.get(), sds, kBatch, infos, 0);
      if (n < 0) throw DdsError("dds_takecdr(" + r.topic + ")", n);
      const int64_t now = util::wall_ns();
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          InspectedSample s;
          s.topic = r.topic;
          s.source_ns = infos[i].source_timestamp;
          s.received_ns = now;
          s.bytes = ddsi_serdata_size(sds[i]);
          s.writer = infos[i].publication_handle;
          if (m.keep_cdr) {
            s.cdr.resize(s.bytes);
            ddsi_serdata_to_ser(sds[i], 0, s.bytes, s.cdr.data());
          }
          decode_sample(*r.def, sds[i], &s);
          // A robot speaks in a partition that names it: what a writer
          // says for another robot is flagged, as the receivers drop it.
          if (const uint32_t k = speaker_of(s.message); s.why.empty() && k != kNamesNoRobot &&
                                                         (r.def->spoken || r.def->radio)) {
            const uint32_t named = m.sender_of.writer(r.reader.get(), s.writer).robot;
            if (!may_speak_for(named, k)) {
              s.why = "for robot " + std::to_string(k) + " from a writer in " +
                      (named == kNamesUnclear ? std::string("a partition of no one robot")
                                              : "robot " + std::to_string(named) + "'s partition");
              s.message = std::monostate{};
            }
          }
          f(s);
          ++total;
        }
        ddsi_serdata_unref(sds[i]);
      }
      if (n < kBatch) break;
    }
  }
  return total;
}

}  // namespace swarm::dds
