#pragma once
// Who may speak for whom (issue 33): a sample is believed for who sent it,
// not for what it says. Each id (a robot's, or the world's one slot) is
// bound to one sending process, as the transport names it (over DDS, its
// participant's GUID): when the caller says so (the world binds robot k to
// the process whose join it granted k; a robot binds the world to the
// process that answered its join), or on first use. A sample for a bound id
// from any other process is refused: the caller drops it, counts it and
// says so, and the honest sender stays bound. Pure: tests name senders by
// number.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

namespace swarm {

// A sending process; {0, 0}: not known (its endpoint is gone).
struct SenderId {
  uint64_t hi = 0, lo = 0;
  bool known() const { return hi != 0 || lo != 0; }
  friend bool operator==(const SenderId&, const SenderId&) = default;
};

class SenderBinding {
 public:
  enum class Verdict {
    kSame,     // bound to this sender
    kFirst,    // was unbound; bound to it now (trust on first use)
    kUnbound,  // no sender bound, and none bound now
    kOther,    // bound to another sender: refuse the sample
  };

  explicit SenderBinding(uint32_t ids) : bound_(ids) {}

  // `id` speaks through `s` from now on (a new join: a robot restarted after
  // a crash is a new process). Ids out of range are ignored.
  void bind(uint32_t id, SenderId s);
  // May `s` speak for `id`? With `trust_first`, an unbound id is bound to
  // `s` now. An id out of range is kUnbound (the codecs refuse those first).
  Verdict check(uint32_t id, SenderId s, bool trust_first);
  SenderId bound(uint32_t id) const;

 private:
  std::vector<SenderId> bound_;
};

// Who asked to join with which nonce, as a watcher sees the joins and the
// world's grants (the monitor, to learn which process is robot k). The
// first process to use a nonce keeps it (a copy of a sniffed nonce from
// another process changes nothing). A grant can come before the join it
// answers (they come from two processes, and a robot just started may be
// matched by the world before the watcher), so a grant is kept until its
// join comes. At most kMax nonces are kept, the oldest forgotten first: a
// stranger sending joins costs no memory.
class JoinAskers {
 public:
  static constexpr size_t kMax = 4096;
  static constexpr uint32_t kNoRobot = UINT32_MAX;
  // `s` asked with `nonce`. If the world already granted it a robot, that
  // robot (now `s`'s); else kNoRobot.
  uint32_t note(uint64_t nonce, SenderId s);
  // The world granted `robot` to `nonce`: who asked with it ({0, 0}: its
  // join has not come yet; note() names the robot when it does).
  SenderId grant(uint64_t nonce, uint32_t robot);
  // Who asked with `nonce` ({0, 0}: nobody we remember).
  SenderId sender(uint64_t nonce) const;
  size_t size() const { return by_nonce_.size(); }

 private:
  struct Entry {
    SenderId sender;
    uint32_t robot = kNoRobot;
  };
  Entry& entry(uint64_t nonce);
  std::unordered_map<uint64_t, Entry> by_nonce_;
  std::deque<uint64_t> order_;
};

// Whose each radio incarnation is (issue 33): a sender numbers its gossip
// within an incarnation (core/link_stats.h), and a message of robot k's
// current incarnation from another process is refused (a stranger that
// sniffed it could otherwise number ahead of the honest robot, or replay
// its messages into the loss counts). A new incarnation is a new process
// (a restarted robot) and is taken, from whoever sends it, and so is the
// old one's again: without DDS Security nothing tells a restart from a
// stranger, and refusing the old numbers would hand a living robot's
// gossip to the first stranger with numbers of its own. At most one entry
// per robot id below `robots`.
class IncarnationOwners {
 public:
  explicit IncarnationOwners(uint32_t robots) : robots_(robots) {}
  // May `s` send robot `sender`'s messages of `incarnation`? A sender not
  // known ({0, 0}) or out of range changes nothing and is let through.
  bool check(uint32_t sender, uint32_t incarnation, SenderId s);

 private:
  struct Owner {
    uint32_t incarnation = 0;
    SenderId process;
  };
  uint32_t robots_;
  std::unordered_map<uint32_t, Owner> owners_;
};

}  // namespace swarm
