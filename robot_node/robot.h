#pragma once
// One robot's mind (docs/design.md, "What runs", "Evolution", "Newscast and how gossip is addressed"): controller, local population of mu
// genomes, self-adaptive evaluation time, newscast gossip. A pure core: it
// knows the world only through step()'s arguments and its peers only through
// a Radio. The same class runs inside the one-process swarm and behind a DDS
// edge in a robot_node process.
//
// Tick accounting (docs/robot.md): step() is called once per world tick with
// the sensors of Frame(t) and the plants eaten in the world step that led to
// it, and returns Motor(t). An evaluation of tau ticks is tau world steps
// driven by its controller: its first motor command is returned by the call
// that starts it, and it finishes in the call that receives the plants of its
// tau-th world step (tau calls later), which also returns the next genome's
// first motor command. So every world step is credited to exactly the genome
// that drove it. The very first call of a fresh robot credits nothing (no
// controller of ours drove the step before it) and only starts evaluating.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/body_types.h"
#include "core/gossip.h"
#include "core/messages.h"
#include "core/radio.h"
#include "core/rng.h"
#include "robot_node/controller.h"
#include "robot_node/newscast.h"
#include "robot_node/robot_def.h"

namespace swarm::proto {
class RobotState;
}

namespace swarm::robot {

// What a robot tells the monitor when an evaluation ends: the shared struct
// of core/messages.h (robot_id, tick, tau, fitness, plants, is_child,
// genome_id, parent_a, parent_b, genome_fitness after the update,
// genome_evaluations, and newscast health: cache_fill, gossip_sent =
// requests + replies sent, gossip_received, gossip_rejected = messages
// rejected + items dropped by validation).
using EvaluationReport = swarm::EvaluationReport;

class Robot {
 public:
  // RNG: Rng(seed, Rng::kRobotStreamBase + id); newscast gets its own stream
  // seeded from that one's first draw. `radio` may be nullptr (no gossip:
  // parents come from the local population only); it must outlive the robot.
  // Throws std::invalid_argument if validate(def) fails or id > max_robot_id.
  Robot(uint32_t id, const RobotDef& def, uint64_t seed, Radio* radio,
        std::vector<uint32_t> seed_peers);

  // One tick; see the tick accounting above. Order: drain the radio into
  // newscast, newscast's periodic work (may send), evaluation bookkeeping
  // (`report` is set iff an evaluation finished in this call, else reset),
  // then the controller's motors for the next world step.
  Motor step(uint64_t now, const Sensors& sensors, int plants_eaten,
             std::optional<EvaluationReport>& report);
  // step() in two halves, for callers that evaluate many robots'
  // controllers at once (ControllerBatch): think() is all of step() but the
  // last act, controller().act(sensors) is step()'s return value.
  void think(uint64_t now, int plants_eaten, std::optional<EvaluationReport>& report);
  const Controller& controller() const { return controller_; }

  uint32_t id() const { return id_; }
  const RobotDef& def() const { return def_; }
  // The evaluation under way.
  uint32_t tau() const { return tau_; }
  const GenomeRecord& current_genome() const {
    return is_child_ ? child_ : population_[local_index_];
  }
  bool evaluating_child() const { return is_child_; }
  uint32_t evaluation_ticks() const { return ticks_; }  // world steps credited so far
  uint32_t evaluation_plants() const { return plants_; }
  // The local population, with fitness = mean of each genome's evaluations
  // (evaluations == 0: initial genome not evaluated yet).
  const std::vector<GenomeRecord>& population() const { return population_; }
  // The robot's fitness (paper §4): that of its most recently completed
  // evaluation; 0 before the first one.
  double last_fitness() const { return last_fitness_; }
  bool has_last_fitness() const { return has_last_fitness_; }
  uint64_t completed_evaluations() const { return completed_; }
  uint64_t children_made() const { return children_made_; }
  uint64_t children_accepted() const { return children_accepted_; }
  // Gossip.
  const Newscast& newscast() const { return newscast_; }
  const std::vector<CacheItem>& cache() const { return newscast_.cache(); }
  size_t cache_fill() const { return newscast_.cache_fill(); }
  const NewscastStats& newscast_stats() const { return newscast_.stats(); }

  // Whole state; a robot restored from it continues bit-identically (motors,
  // reports, messages sent), given the same def and the same inputs.
  void save(proto::RobotState* out) const;
  // "" on success; otherwise the reason, and the robot is unchanged.
  // REQUIRES: this robot was built with the same id and RobotDef.
  std::string restore(const proto::RobotState& in);

 private:
  void start_evaluation();
  void finish_evaluation(uint64_t now, EvaluationReport& report);
  void make_child();
  const GenomeRecord* tournament();
  uint64_t next_genome_id() { return (static_cast<uint64_t>(id_) << 40) | next_serial_++; }

  uint32_t id_;
  RobotDef def_;
  Rng rng_;
  Radio* radio_;
  Newscast newscast_;
  Controller controller_;
  std::vector<GenomeRecord> population_;
  Population shared_population_;  // population_ as last shared with peers
  bool shared_dirty_ = true;
  uint64_t next_serial_ = 1;
  uint32_t initial_next_ = 0;  // initial genomes are evaluated first, in turn

  // The evaluation under way.
  bool started_ = false;
  bool is_child_ = false;
  uint32_t local_index_ = 0;
  GenomeRecord child_;
  uint32_t tau_ = 0;
  uint32_t ticks_ = 0;
  uint32_t plants_ = 0;

  double last_fitness_ = 0.0;
  bool has_last_fitness_ = false;
  uint64_t completed_ = 0;
  uint64_t children_made_ = 0;
  uint64_t children_accepted_ = 0;

  // Scratch, kept to avoid allocations per tick.
  std::vector<GossipMessage> inbox_;
  std::vector<GossipMessage> outbox_;
  std::vector<const GenomeRecord*> pool_;
};

}  // namespace swarm::robot
