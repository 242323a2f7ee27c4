#pragma once
// Thin RAII over the Cyclone DDS C API: every handle is deleted exactly once,
// every return code is checked, and a failure names the call and Cyclone's
// reason (dds_strretcode). Constructors that cannot succeed throw DdsError;
// everything else returns values. Only dds/ (and the benchmarks and tests of
// the DDS edge) include this (docs/design.md, "Layout and dependency rules").

#include <dds/dds.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace swarm::dds {

class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what, dds_return_t rc)
      : std::runtime_error(what + ": " + dds_strretcode(rc)), rc_(rc) {}
  dds_return_t rc() const { return rc_; }

 private:
  dds_return_t rc_;
};

// Throws DdsError if `rc` is negative; returns it otherwise.
inline dds_return_t check(dds_return_t rc, const char* what) {
  if (rc < 0) throw DdsError(what, rc);
  return rc;
}

// Owns one entity handle (participant, topic, reader, writer, waitset,
// condition, domain). Move-only; deleting a parent deletes its children in
// Cyclone, so children must be destroyed first (declare them after).
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t h) : h_(h) {}
  ~Entity() { reset(); }
  Entity(Entity&& o) noexcept : h_(std::exchange(o.h_, 0)) {}
  Entity& operator=(Entity&& o) noexcept {
    if (this != &o) {
      reset();
      h_ = std::exchange(o.h_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return h_; }
  explicit operator bool() const { return h_ > 0; }
  void reset() {
    if (h_ > 0) dds_delete(h_);
    h_ = 0;
  }

 private:
  dds_entity_t h_ = 0;
};

// QoS built explicitly, one setting per call.
class Qos {
 public:
  Qos() : q_(dds_create_qos()) {}
  ~Qos() { dds_delete_qos(q_); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;

  Qos& reliable(dds_duration_t max_blocking = DDS_MSECS(100)) {
    dds_qset_reliability(q_, DDS_RELIABILITY_RELIABLE, max_blocking);
    return *this;
  }
  Qos& best_effort() {
    dds_qset_reliability(q_, DDS_RELIABILITY_BEST_EFFORT, 0);
    return *this;
  }
  Qos& keep_last(int32_t depth) {
    dds_qset_history(q_, DDS_HISTORY_KEEP_LAST, depth);
    return *this;
  }
  Qos& keep_all() {
    dds_qset_history(q_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
    return *this;
  }
  Qos& volatile_durability() {
    dds_qset_durability(q_, DDS_DURABILITY_VOLATILE);
    return *this;
  }
  // Not matched with this participant's own writers.
  Qos& ignore_local() {
    dds_qset_ignorelocal(q_, DDS_IGNORELOCAL_PARTICIPANT);
    return *this;
  }
  Qos& transient_local() {
    dds_qset_durability(q_, DDS_DURABILITY_TRANSIENT_LOCAL);
    return *this;
  }
  Qos& partition(const std::string& name) {
    dds_qset_partition1(q_, name.c_str());
    return *this;
  }
  Qos& partitions(const std::vector<std::string>& names) {
    std::vector<const char*> ps;
    for (const auto& n : names) ps.push_back(n.c_str());
    dds_qset_partition(q_, static_cast<uint32_t>(ps.size()), ps.data());
    return *this;
  }
  Qos& user_data(const std::string& bytes) {
    dds_qset_userdata(q_, bytes.data(), bytes.size());
    return *this;
  }
  Qos& property(const std::string& name, const std::string& value) {
    dds_qset_prop(q_, name.c_str(), value.c_str());
    return *this;
  }
  const dds_qos_t* get() const { return q_; }

 private:
  dds_qos_t* q_;
};

// A domain created with an explicit Cyclone XML configuration, so that one
// process can hold two domains with different settings (docs/design.md, "What runs": the
// lossless "body" and the lossy "radio"). Deleting it deletes everything in it.
inline Entity create_domain(dds_domainid_t id, const std::string& config_xml) {
  const dds_entity_t d = dds_create_domain(id, config_xml.empty() ? nullptr : config_xml.c_str());
  check(d, ("dds_create_domain(" + std::to_string(id) + ")").c_str());
  return Entity(d);
}

inline Entity create_participant(dds_domainid_t id, const Qos* qos = nullptr) {
  const dds_entity_t p = dds_create_participant(id, qos ? qos->get() : nullptr, nullptr);
  check(p, ("dds_create_participant(" + std::to_string(id) + ")").c_str());
  return Entity(p);
}

inline Entity create_topic(const Entity& participant, const dds_topic_descriptor_t* desc,
                           const std::string& name, const Qos* qos = nullptr) {
  const dds_entity_t t =
      dds_create_topic(participant.get(), desc, name.c_str(), qos ? qos->get() : nullptr, nullptr);
  check(t, ("dds_create_topic(" + name + ")").c_str());
  return Entity(t);
}

inline Entity create_publisher(const Entity& participant, const Qos* qos) {
  const dds_entity_t p = dds_create_publisher(participant.get(), qos ? qos->get() : nullptr, nullptr);
  check(p, "dds_create_publisher");
  return Entity(p);
}

inline Entity create_subscriber(const Entity& participant, const Qos* qos) {
  const dds_entity_t s =
      dds_create_subscriber(participant.get(), qos ? qos->get() : nullptr, nullptr);
  check(s, "dds_create_subscriber");
  return Entity(s);
}

// `parent`: a participant or a publisher.
inline Entity create_writer(const Entity& parent, const Entity& topic, const Qos& qos) {
  const dds_entity_t w = dds_create_writer(parent.get(), topic.get(), qos.get(), nullptr);
  check(w, "dds_create_writer");
  return Entity(w);
}

// `parent`: a participant or a subscriber.
inline Entity create_reader(const Entity& parent, const Entity& topic, const Qos& qos) {
  const dds_entity_t r = dds_create_reader(parent.get(), topic.get(), qos.get(), nullptr);
  check(r, "dds_create_reader");
  return Entity(r);
}

// A waitset with a read condition per reader attached (attach id = index) and
// a guard condition to wake it from another thread.
class WaitSet {
 public:
  explicit WaitSet(const Entity& participant)
      : ws_(check(dds_create_waitset(participant.get()), "dds_create_waitset")),
        guard_(check(dds_create_guardcondition(participant.get()), "dds_create_guardcondition")) {
    check(dds_waitset_attach(ws_.get(), guard_.get(), kGuard), "dds_waitset_attach(guard)");
  }
  // Attaches "any sample not read" of `reader`; returns its attach id.
  int attach_reader(const Entity& reader) {
    Entity cond(check(dds_create_readcondition(reader.get(), DDS_ANY_STATE), "dds_create_readcondition"));
    const int id = static_cast<int>(conds_.size());
    check(dds_waitset_attach(ws_.get(), cond.get(), id), "dds_waitset_attach");
    conds_.push_back(std::move(cond));
    return id;
  }
  // Detaches what attach_reader() returned `id` for (call it before the
  // reader goes).
  void detach(int id) { conds_.at(static_cast<size_t>(id)).reset(); }
  // Waits until a reader has data, wake() is called, or `timeout` passes.
  // Returns how many conditions triggered (0 = timeout).
  int wait(dds_duration_t timeout) {
    dds_attach_t xs[16];
    const dds_return_t n = dds_waitset_wait(ws_.get(), xs, 16, timeout);
    if (n < 0) throw DdsError("dds_waitset_wait", n);
    for (dds_return_t i = 0; i < n && i < 16; ++i) {
      if (xs[i] == kGuard) dds_set_guardcondition(guard_.get(), false);
    }
    return static_cast<int>(n);
  }
  void wake() { dds_set_guardcondition(guard_.get(), true); }

 private:
  static constexpr dds_attach_t kGuard = -1;
  std::vector<Entity> conds_;  // deleted before the waitset (declared... see below)
  Entity ws_;
  Entity guard_;
};

// Calls f(const T&, const dds_sample_info_t&) for each valid sample that
// `get(reader, samples, infos, n)` (dds_take or a dds_read variant, with
// loaned buffers, returned before this returns) hands over, in batches until
// none is left. Returns the number of valid samples.
template <class T, class Get, class F>
int each_sample(dds_entity_t reader, Get&& get, const char* what, F&& f) {
  constexpr int kBatch = 64;
  int total = 0;
  for (;;) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = get(reader, samples, infos, kBatch);
    if (n < 0) throw DdsError(what, n);
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        f(*static_cast<const T*>(samples[i]), infos[i]);
        ++total;
      }
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n < kBatch) return total;
  }
}

// Takes every available sample of type T from `reader`; `reader` as a raw
// handle too, for a listener's argument.
template <class T, class F>
int take_all(dds_entity_t reader, F&& f) {
  return each_sample<T>(
      reader,
      [](dds_entity_t r, void** s, dds_sample_info_t* i, int n) { return dds_take(r, s, i, n, n); },
      "dds_take", std::forward<F>(f));
}
template <class T, class F>
int take_all(const Entity& reader, F&& f) {
  return take_all<T>(reader.get(), std::forward<F>(f));
}

}  // namespace swarm::dds
