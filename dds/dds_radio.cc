#include "dds/dds_radio.h"

#include <dds/ddsi/ddsi_serdata.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <random>

#include "core/run_partition.h"
#include "dds/dds_bus.h"
#include "util/text.h"
#include "util/wall_clock.h"

namespace swarm::dds {
namespace {

constexpr const char* kTopic = "swarm_gossip";

uint64_t count_gossip_endpoints(Entity& builtin, uint64_t* known, const char* what) {
  if (!builtin) return *known;
  // Each endpoint once: samples already read stay, marked read.
  each_sample<dds_builtintopic_endpoint_t>(
      builtin.get(),
      [](dds_entity_t r, void** s, dds_sample_info_t* i, int n) {
        return dds_read_mask(r, s, i, n, n, DDS_NOT_READ_SAMPLE_STATE);
      },
      what,
      [&](const dds_builtintopic_endpoint_t& ep, const dds_sample_info_t&) {
        if (std::strcmp(ep.topic_name, kTopic) == 0) ++*known;
      });
  return *known;
}

}  // namespace

std::string to_string(const RadioCounters& c) {
  return std::to_string(c.sent) + " sent, " + std::to_string(c.received) + " received; dropped " +
         std::to_string(c.dropped_queue) + " queue full, " + std::to_string(c.dropped_decode) +
         " undecodable, " + std::to_string(c.dropped_foreign) + " foreign, " +
         std::to_string(c.dropped_sender) + " as another robot, " + std::to_string(c.dropped_incarnation) +
         " of another's incarnation; " +
         std::to_string(c.writers_made) + " writers made, " + std::to_string(c.writers_evicted) +
         " evicted";
}

// The destination is right after the 4-byte encapsulation header in the
// plain encodings of a final type (XCDR1 and XCDR2, big or little endian:
// the header's second byte is 0, 1, 6 or 7, odd for little).
bool gossip_destination(const ddsi_serdata* sd, uint32_t* out) {
  unsigned char head[8];
  if (ddsi_serdata_size(sd) < sizeof head) return false;
  ddsi_serdata_to_ser(sd, 0, sizeof head, head);
  if (head[0] != 0 || (head[1] != 0 && head[1] != 1 && head[1] != 6 && head[1] != 7)) return false;
  const bool little = (head[1] & 1) != 0;
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<uint32_t>(head[4 + (little ? k : 3 - k)]) << (8 * k);
  *out = v;
  return true;
}

DdsRadio::DdsRadio(uint32_t self, const RadioDef& def)
    : self_(self), def_(def), owners_(def.limits.robots), incarnation_(std::random_device{}()) {
  if (def_.writers == GossipWriters::kGroups && def_.groups == 0) def_.groups = 1;
  NetworkDef net = radio_network(def.net);
  // With multicast, a writer with more than one reader sends once to the
  // readers' multicast address, and on one host every participant takes
  // it (Linux delivers a group's datagrams to every socket bound to the
  // port): every robot would take every group's gossip. Discovery only.
  if (net.multicast && def_.writers == GossipWriters::kGroups) net.role_allow_multicast = "spdp";
  domain_ = acquire_domain(def.domain, domain_config(def.domain, net, def.xmit_loss_permille));
  Qos pq;
  if (!def.identity.empty()) pq.user_data(def.identity);
  for (const auto& [name, value] : security_properties(def.net.security)) pq.property(name, value);
  participant_ = create_participant(def.domain, &pq);
  Qos tq;
  tq.best_effort();
  topic_ = create_topic(participant_, &swarm_dds_Gossip_desc, kTopic, &tq);
  Qos sq;
  sq.partition(from_any_robot(in_run(def_.net.run, def_.partition(def_.group_of(self)))));
  subscriber_ = create_subscriber(participant_, &sq);
  Qos rq;
  rq.best_effort().keep_last(32);
  // Samples are taken in Cyclone's listener, on the radio domain's receive
  // thread that is awake for them anyway: a thread of ours would be one more
  // wake-up per message.
  dds_listener_t* l = dds_create_listener(this);
  dds_lset_data_available(l, &DdsRadio::on_data_available);
  reader_ = Entity(check(dds_create_reader(subscriber_.get(), topic_.get(), rq.get(), l),
                         "dds_create_reader(gossip)"));
  dds_delete_listener(l);
  publications_ = Entity(check(
      dds_create_reader(participant_.get(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      "dds_create_reader(DCPSPublication)"));
  subscriptions_ = Entity(check(
      dds_create_reader(participant_.get(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
      "dds_create_reader(DCPSSubscription)"));
  if (def_.writers != GossipWriters::kCache) {
    for (uint32_t g : def_.groups_written_by(self_, def_.peers)) writer_for(g);
  }
  endpoints_expected_ = def_.endpoints_expected(def_.peers);
}

DdsRadio::~DdsRadio() {
  // The listener must not fire into a half-destroyed radio: the reader goes
  // first (Cyclone waits for a callback under way).
  reader_.reset();
  dds_sample_free(&recv_wire_, &swarm_dds_Gossip_desc, DDS_FREE_CONTENTS);
}

void DdsRadio::send(GossipMessage msg, uint64_t) {
  // On the caller's thread: a best-effort write never blocks, and handing
  // the message to a thread of ours cost a wake-up per message.
  std::lock_guard<std::mutex> wl(writers_mu_);
  to_wire(msg, &send_wire_);
  send_wire_.msg.incarnation = incarnation_;
  {
    std::lock_guard<std::mutex> lock(mu_);
    send_wire_.msg.seq = links_.next_seq(msg.destination);
  }
  send_wire_.msg.sent_ns = util::wall_ns();
  const dds_return_t rc = dds_write(writer_for(def_.group_of(msg.destination)).get(), &send_wire_.msg);
  std::lock_guard<std::mutex> lock(mu_);
  if (rc >= 0) ++counters_.sent;
}

void DdsRadio::receive(uint32_t node, uint64_t, std::vector<GossipMessage>& out) {
  if (node != self_) return;
  std::lock_guard<std::mutex> lock(mu_);
  for (auto& m : inbox_) out.push_back(std::move(m));
  inbox_.clear();
}

RadioCounters DdsRadio::counters() const {
  std::lock_guard<std::mutex> lock(mu_);
  return counters_;
}

std::vector<LinkCount> DdsRadio::links() const {
  std::lock_guard<std::mutex> lock(mu_);
  return links_.snapshot();
}

uint32_t DdsRadio::matched_peers() const {
  std::lock_guard<std::mutex> lock(writers_mu_);
  return matched_peers_locked();
}

bool DdsRadio::discovered() const {
  std::lock_guard<std::mutex> lock(writers_mu_);
  return matched_peers_locked() >= writers_.size();
}

uint32_t DdsRadio::matched_peers_locked() const {
  uint32_t out = 0;
  for (const auto& [dest, pw] : writers_) {
    dds_publication_matched_status_t st{};
    if (dds_get_publication_matched_status(pw.second.get(), &st) >= 0 && st.current_count > 0) ++out;
  }
  dds_subscription_matched_status_t rs{};
  if (dds_get_subscription_matched_status(reader_.get(), &rs) < 0) return 0;
  return std::min(out, rs.current_count);
}

uint64_t DdsRadio::gossip_writers_known() {
  return count_gossip_endpoints(publications_, &writers_known_, "dds_read_mask(DCPSPublication)");
}

uint64_t DdsRadio::gossip_readers_known() {
  return count_gossip_endpoints(subscriptions_, &readers_known_, "dds_read_mask(DCPSSubscription)");
}

uint64_t DdsRadio::endpoints_expected() const { return endpoints_expected_; }

bool DdsRadio::ready() {
  if (def_.writers == GossipWriters::kCache) return gossip_readers_known() >= endpoints_expected();
  return discovered() && gossip_writers_known() >= endpoints_expected();
}

double DdsRadio::await_ready(double timeout_s, const std::function<bool()>& poll) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto since = [&t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  while (since() < timeout_s && !ready() && poll()) {
  }
  const double took = since();
  const auto others = def_.peers.empty() ? 0 : def_.peers.size() - 1;
  spdlog::info("radio ({} writers): {} of {} peers matched, {} gossip writers and {} readers known "
               "({} expected) after {:.2f} s",
               to_string(def_.writers), matched_peers(), others, gossip_writers_known(),
               gossip_readers_known(), endpoints_expected_, took);
  stop_counting();
  return took;
}

void DdsRadio::stop_counting() {
  publications_.reset();
  subscriptions_.reset();
}

Entity& DdsRadio::writer_for(uint32_t group) {
  auto it = writers_.find(group);
  if (it != writers_.end()) {
    lru_.remove(group);
    lru_.push_front(group);
    return it->second.second;
  }
  if (writers_.size() >= def_.max_writers && !lru_.empty()) {
    writers_.erase(lru_.back());
    lru_.pop_back();
    std::lock_guard<std::mutex> lock(mu_);
    ++counters_.writers_evicted;
  }
  Qos pq;
  pq.partition(from_robot(in_run(def_.net.run, def_.partition(group)), self_));
  Entity pub = create_publisher(participant_, &pq);
  Qos wq;
  wq.best_effort().keep_last(8);
  Entity w = create_writer(pub, topic_, wq);
  lru_.push_front(group);
  auto& slot = writers_[group];
  slot = {std::move(pub), std::move(w)};
  std::lock_guard<std::mutex> lock(mu_);
  ++counters_.writers_made;
  return slot.second;
}

void DdsRadio::on_data_available(dds_entity_t reader, void* arg) {
  auto* self = static_cast<DdsRadio*>(arg);
  try {
    self->take(reader);
  } catch (const std::exception& e) {
    spdlog::error("radio listener: {}", e.what());
  }
}

void DdsRadio::take(dds_entity_t reader) {
  // Serialized samples, so that a copy for another robot of our group
  // (kGroups: about N/G - 1 of them per message) is dropped by its header
  // alone, and ours is decoded once, into buffers kept between messages.
  constexpr uint32_t kBatch = 16;
  for (;;) {
    ddsi_serdata* sd[kBatch];
    dds_sample_info_t info[kBatch];
    const dds_return_t n = dds_takecdr(reader, sd, kBatch, info, DDS_ANY_STATE);
    if (n < 0) {
      spdlog::error("dds_takecdr(gossip): {}", dds_strretcode(n));
      return;
    }
    for (dds_return_t i = 0; i < n; ++i) {
      uint32_t dest = 0;
      if (info[i].valid_data && gossip_destination(sd[i], &dest) && dest == self_) {
        decode(sd[i], reader, info[i].publication_handle);
      }
      ddsi_serdata_unref(sd[i]);
    }
    if (static_cast<uint32_t>(n) < kBatch) return;
  }
}

void DdsRadio::decode(const ddsi_serdata* sd, dds_entity_t reader, dds_instance_handle_t writer) {
  GossipMessage m;
  std::string why = "it does not deserialize";
  std::lock_guard<std::mutex> rl(recv_mu_);
  if (ddsi_serdata_to_sample(sd, &recv_wire_, nullptr, nullptr)) why = from_wire(recv_wire_, def_.limits, &m);
  const Writer from = why.empty() ? sender_of_.writer(reader, writer) : Writer{};
  const uint32_t named = from.robot;
  const int64_t now = util::wall_ns();
  std::lock_guard<std::mutex> lock(mu_);
  if (!why.empty()) {
    if (++counters_.dropped_decode == 1) spdlog::warn("gossip sample dropped: {}", why);
    return;
  }
  if (m.destination != self_) {
    ++counters_.dropped_foreign;
    return;
  }
  if (!may_speak_for(named, m.sender)) {
    if (++counters_.dropped_sender == 1 || counters_.dropped_sender % 1000 == 0) {
      spdlog::warn("gossip sample #{} dropped: sent as robot {} from a writer in {}", counters_.dropped_sender,
                   m.sender, named == kNamesUnclear ? std::string("a partition of no one robot")
                                                    : "robot " + std::to_string(named) + "'s partition");
    }
    return;
  }
  if (!owners_.check(m.sender, recv_wire_.incarnation, from.process)) {
    if (++counters_.dropped_incarnation == 1 || counters_.dropped_incarnation % 1000 == 0) {
      spdlog::warn("gossip sample #{} dropped: robot {}'s incarnation {} from another process than the one "
                   "that numbers it", counters_.dropped_incarnation, m.sender, recv_wire_.incarnation);
    }
    return;
  }
  // Counted as the transport delivered it, before our queue may drop it.
  links_.on_received(m.sender, recv_wire_.incarnation, recv_wire_.seq, recv_wire_.sent_ns, now);
  if (inbox_.size() >= def_.max_queue) {
    ++counters_.dropped_queue;
    return;
  }
  inbox_.push_back(std::move(m));
  ++counters_.received;
}

}  // namespace swarm::dds
