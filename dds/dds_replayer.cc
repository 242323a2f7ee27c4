#include "dds/dds_replayer.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <map>

#include "core/run_partition.h"
#include "dds/dds_bus.h"
#include "dds/dds_topics.h"
#include "util/wall_clock.h"

namespace swarm::dds {

struct DdsReplayer::Impl {
  struct Out {
    Entity topic, publisher, writer, probe;
    const ddsi_sertype* type = nullptr;  // the topic's, learnt by the probe
  };
  std::shared_ptr<Entity> body_dom, radio_dom;
  Entity body, radio;
  std::map<std::string, Out> out;
  const std::atomic<bool>* stop = nullptr;
};

DdsReplayer::DdsReplayer(uint32_t domain, const NetworkDef& net, const std::vector<std::string>& topics,
                         const std::atomic<bool>& stop)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.stop = &stop;
  m.body_dom = acquire_domain(body_domain(domain), domain_config(body_domain(domain), net));
  m.radio_dom = acquire_domain(radio_domain(domain), domain_config(radio_domain(domain), radio_network(net)));
  Qos pq;
  pq.user_data(format_identity(this_process("replay")));
  m.body = create_participant(body_domain(domain), &pq);
  m.radio = create_participant(radio_domain(domain), &pq);
  for (const std::string& name : topics) {
    const TopicDef* td = find_topic(name);
    Entity& part = td->radio ? m.radio : m.body;
    Impl::Out o;
    Qos tq;
    tq.reliable().volatile_durability();
    if (td->radio) tq.best_effort();
    o.topic = create_topic(part, td->desc, name, &tq);
    Qos gq;
    if (td->radio) {
      gq.partition(in_run(net.run, "robot.replay"));
    } else if (td->spoken) {
      // A robot's topics, where the world and a monitor hear robots (as a
      // writer that speaks for no robot in particular).
      gq.partition(replay_speaker_partition(net.run));
    } else if (!net.run.empty()) {
      gq.partitions(body_partitions(net.run));
    }
    o.publisher = create_publisher(part, &gq);
    Qos wq;
    if (td->radio) {
      wq.best_effort().keep_last(64);
    } else {
      wq.reliable().keep_all();
    }
    o.writer = create_writer(o.publisher, o.topic, wq);
    o.type = sertype_of(part, *td, &o.probe);
    m.out.emplace(name, std::move(o));
  }
}

DdsReplayer::~DdsReplayer() = default;

uint32_t DdsReplayer::matched(const std::string& topic) const {
  const auto it = impl_->out.find(topic);
  if (it == impl_->out.end()) return 0;
  dds_publication_matched_status_t st{};
  if (dds_get_publication_matched_status(it->second.writer.get(), &st) < 0) return 0;
  return st.current_count;
}

std::string DdsReplayer::write(const std::string& topic, const std::string& cdr, int64_t patience_ns) {
  const auto it = impl_->out.find(topic);
  if (it == impl_->out.end()) return "topic " + topic + " is not being replayed";
  ddsrt_iovec_t iov;
  iov.iov_base = const_cast<char*>(cdr.data());
  iov.iov_len = static_cast<ddsrt_iov_len_t>(cdr.size());
  const int64_t t0 = util::wall_ns();
  for (;;) {
    ddsi_serdata* sd = ddsi_serdata_from_ser_iov(it->second.type, SDK_DATA, 1, &iov, cdr.size());
    if (!sd) return "a " + topic + " sample that does not deserialize";
    const dds_return_t rc = dds_writecdr(it->second.writer.get(), sd);  // takes our reference
    if (rc == DDS_RETCODE_OK) return "";
    const bool stopped = impl_->stop->load(std::memory_order_relaxed);
    if (rc != DDS_RETCODE_TIMEOUT || stopped || util::wall_ns() - t0 >= patience_ns) {
      return std::string("dds_writecdr(") + topic + "): " + dds_strretcode(rc);
    }
  }
}

void DdsReplayer::wait_for_acks(int64_t timeout_ns) {
  for (auto& [name, o] : impl_->out) dds_wait_for_acks(o.writer.get(), timeout_ns);
}

}  // namespace swarm::dds
