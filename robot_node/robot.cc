#include "robot_node/robot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "robot_node/genome.h"
#include "robot_node/state_codec.h"
#include "robot_state.pb.h"

namespace swarm::robot {
namespace {

constexpr uint32_t kFormatVersion = 1;

const RobotDef& checked(const RobotDef& def, uint32_t id) {
  if (DefError e = validate(def); !e.ok()) throw std::invalid_argument("RobotDef: " + to_string(e));
  if (id > def.newscast.max_robot_id) {
    throw std::invalid_argument("robot id " + std::to_string(id) + " > newscast.max_robot_id " +
                                std::to_string(def.newscast.max_robot_id));
  }
  return def;
}

// A checkpointed genome must lie in the gene space it was made in, as a
// received one must (newscast applies the same check).
std::string check_genome(const RobotDef& def, const proto::GenomeState& g, const char* what) {
  const std::vector<double> genes(g.genes().begin(), g.genes().end());
  const GeneCheck c = check_genes(gene_space(def.evolution), def.newscast.max_fitness, genes,
                                  g.fitness());
  if (c == GeneCheck::kGenesOk) return "";
  if (c == GeneCheck::kWrongGeneCount) {
    return std::string(what) + ": has " + std::to_string(g.genes_size()) + " genes, want " +
           std::to_string(kGeneCount);
  }
  return std::string(what) + ": " + to_string(c);
}

}  // namespace

Robot::Robot(uint32_t id, const RobotDef& def, uint64_t seed, Radio* radio,
             std::vector<uint32_t> seed_peers)
    : id_(id),
      def_(checked(def, id)),
      rng_(seed, Rng::kRobotStreamBase + id),
      radio_(radio),
      newscast_(id, def.newscast, gene_space(def.evolution), rng_.next(), std::move(seed_peers)),
      controller_(def.body.max_speed) {
  // paper §3.3 initialisation: every gene U[0,1].
  population_.reserve(def_.evolution.mu);
  for (uint32_t i = 0; i < def_.evolution.mu; ++i) {
    GenomeRecord g;
    g.id = next_genome_id();
    g.lineage = g.id;
    g.genes = random_genes(def_.evolution, rng_);
    population_.push_back(std::move(g));
  }
  start_evaluation();
}

Motor Robot::step(uint64_t now, const Sensors& sensors, int plants_eaten,
                  std::optional<EvaluationReport>& report) {
  think(now, plants_eaten, report);
  return controller_.act(sensors);
}

void Robot::think(uint64_t now, int plants_eaten, std::optional<EvaluationReport>& report) {
  report.reset();
  if (radio_ != nullptr) {
    inbox_.clear();
    radio_->receive(id_, now, inbox_);
    // The population as shared with peers: rebuilt only when it changed (an
    // evaluation ended), so every message about us shares one copy.
    if (shared_dirty_) {
      shared_population_ = Population(population_);
      shared_dirty_ = false;
    }
    for (GossipMessage& m : inbox_) {
      newscast_.on_message(std::move(m), now, shared_population_, outbox_);
    }
    newscast_.tick(now, shared_population_, outbox_);
    for (GossipMessage& m : outbox_) radio_->send(std::move(m), now);
    outbox_.clear();
  }
  if (started_) {
    plants_ += static_cast<uint32_t>(std::max(0, plants_eaten));
    if (++ticks_ >= tau_) {
      finish_evaluation(now, report.emplace());
      shared_dirty_ = true;
      start_evaluation();
    }
  } else {
    started_ = true;  // first call: nothing of ours drove the step before it
  }
}

// paper §3.3 survivor selection, "at the beginning of each evaluation".
void Robot::start_evaluation() {
  const EvolutionDef& evo = def_.evolution;
  if (initial_next_ < evo.mu) {
    is_child_ = false;
    local_index_ = initial_next_++;
  } else if (rng_.bernoulli(evo.rho)) {
    is_child_ = false;
    local_index_ = rng_.below(evo.mu);
  } else {
    make_child();
  }
  const GenomeRecord& g = current_genome();
  tau_ = tau_of(evo, g.genes[kTauGene]);
  ticks_ = 0;
  plants_ = 0;
  controller_.set_weights(g.genes);
}

// Binary tournament over every evaluated genome we know; ties keep the first drawn.
const GenomeRecord* Robot::tournament() {
  const uint32_t n = static_cast<uint32_t>(pool_.size());
  const GenomeRecord* a = pool_[rng_.below(n)];
  const GenomeRecord* b = pool_[rng_.below(n)];
  return b->fitness > a->fitness ? b : a;
}

void Robot::make_child() {
  // Parents: own population plus every population in the newscast cache
  // (paper §3.3: selection over all genomes in all robots). Genomes never
  // evaluated carry no fitness and are left out; after the initial round our
  // own population is always fully evaluated, so the pool is never empty.
  pool_.clear();
  for (const GenomeRecord& g : population_) {
    if (g.evaluations > 0) pool_.push_back(&g);
  }
  for (const CacheItem& item : newscast_.cache()) {
    for (const GenomeRecord& g : item.population) {
      if (g.evaluations > 0) pool_.push_back(&g);
    }
  }
  const GenomeRecord* pa = tournament();
  const GenomeRecord* pb = tournament();
  child_.id = next_genome_id();
  child_.parent_a = pa->id;
  child_.parent_b = pb->id;
  child_.lineage = pa->lineage != 0 ? pa->lineage : pa->id;  // 0: a genome of a checkpoint from before lineages
  average_crossover(pa->genes, pb->genes, child_.genes);
  mutate(def_.evolution, rng_, child_.genes);
  child_.fitness = 0.0;
  child_.evaluations = 0;
  is_child_ = true;
  local_index_ = 0;  // unused while a child is evaluated; canonical for save()
  ++children_made_;
}

void Robot::finish_evaluation(uint64_t now, EvaluationReport& r) {
  const double f = 100.0 * static_cast<double>(plants_) / static_cast<double>(tau_);
  last_fitness_ = f;
  has_last_fitness_ = true;
  ++completed_;
  r = EvaluationReport{};
  r.robot_id = id_;
  r.tick = now;
  r.tau = tau_;
  r.fitness = f;
  r.plants = plants_;
  r.is_child = is_child_;
  const NewscastStats& ns = newscast_.stats();
  r.cache_fill = static_cast<uint32_t>(newscast_.cache_fill());
  r.gossip_sent = ns.requests_sent + ns.replies_sent;
  r.gossip_received = ns.received;
  r.gossip_rejected = ns.messages_rejected() + ns.items_dropped();
  double age = 0.0;
  for (const CacheItem& item : newscast_.cache()) {
    r.cache_peers.push_back(item.robot_id);
    age += static_cast<double>(now >= item.timestamp ? now - item.timestamp : 0);
  }
  if (!r.cache_peers.empty()) age /= static_cast<double>(r.cache_peers.size());
  r.cache_age_mean = age;
  if (!is_child_) {
    // Re-evaluation: fitness becomes the mean of all its evaluations.
    GenomeRecord& g = population_[local_index_];
    g.fitness = (g.fitness * g.evaluations + f) / (g.evaluations + 1.0);
    ++g.evaluations;
    r.genome_id = g.id;
    r.parent_a = g.parent_a;
    r.parent_b = g.parent_b;
    r.genome_fitness = g.fitness;
    r.genome_evaluations = g.evaluations;
    return;
  }
  child_.fitness = f;
  child_.evaluations = 1;
  r.genome_id = child_.id;
  r.parent_a = child_.parent_a;
  r.parent_b = child_.parent_b;
  r.genome_fitness = f;
  r.genome_evaluations = 1;
  // The worst local genome (lowest index among equals) is replaced if the
  // child is strictly better.
  size_t worst = 0;
  for (size_t i = 1; i < population_.size(); ++i) {
    if (population_[i].fitness < population_[worst].fitness) worst = i;
  }
  if (f > population_[worst].fitness) {
    population_[worst] = child_;
    ++children_accepted_;
  }
}

void Robot::save(proto::RobotState* out) const {
  out->Clear();
  out->set_format_version(kFormatVersion);
  out->set_robot_id(id_);
  out->set_gene_count(kGeneCount);
  for (const GenomeRecord& g : population_) save_genome(g, out->add_population());
  for (uint64_t w : rng_.state()) out->add_rng(w);
  proto::EvaluationState* e = out->mutable_evaluation();
  e->set_started(started_);
  e->set_is_child(is_child_);
  e->set_local_index(local_index_);
  if (is_child_) save_genome(child_, e->mutable_child());
  e->set_tau(tau_);
  e->set_ticks(ticks_);
  e->set_plants(plants_);
  out->set_initial_next(initial_next_);
  out->set_next_serial(next_serial_);
  out->set_has_last_fitness(has_last_fitness_);
  out->set_last_fitness(last_fitness_);
  out->set_completed_evaluations(completed_);
  out->set_children_made(children_made_);
  out->set_children_accepted(children_accepted_);
  newscast_.save(out->mutable_newscast());
}

std::string Robot::restore(const proto::RobotState& in) {
  if (in.format_version() != kFormatVersion) {
    return "format_version " + std::to_string(in.format_version()) + " is not " +
           std::to_string(kFormatVersion);
  }
  if (in.robot_id() != id_) {
    return "state is of robot " + std::to_string(in.robot_id()) + ", this is robot " +
           std::to_string(id_);
  }
  if (in.gene_count() != static_cast<uint32_t>(kGeneCount)) return "gene_count mismatch";
  if (in.population_size() != static_cast<int>(def_.evolution.mu)) {
    return "population has " + std::to_string(in.population_size()) + " genomes, mu is " +
           std::to_string(def_.evolution.mu);
  }
  for (const proto::GenomeState& g : in.population()) {
    if (std::string err = check_genome(def_, g, "population genome"); !err.empty()) return err;
  }
  if (in.rng_size() != 4) return "rng must have 4 words";
  Rng::State st;
  for (int i = 0; i < 4; ++i) st[i] = in.rng(i);
  if (st[0] == 0 && st[1] == 0 && st[2] == 0 && st[3] == 0) return "rng state is all zero";
  const proto::EvaluationState& e = in.evaluation();
  if (e.tau() < 1) return "evaluation.tau must be >= 1";
  if (e.ticks() >= e.tau()) return "evaluation.ticks must be < evaluation.tau";
  if (e.is_child()) {
    if (std::string err = check_genome(def_, e.child(), "evaluation.child"); !err.empty()) return err;
  } else if (e.local_index() >= def_.evolution.mu) {
    return "evaluation.local_index out of range";
  }
  if (in.initial_next() > def_.evolution.mu) return "initial_next > mu";
  if (in.next_serial() < 1 || in.next_serial() >= (uint64_t{1} << 40)) return "next_serial out of range";
  // Newscast validates its part and commits only on success; then we commit.
  if (std::string err = newscast_.restore(in.newscast()); !err.empty()) return err;

  population_.clear();
  for (const proto::GenomeState& g : in.population()) population_.push_back(load_genome(g));
  shared_dirty_ = true;
  rng_.set_state(st);
  started_ = e.started();
  is_child_ = e.is_child();
  local_index_ = is_child_ ? 0 : e.local_index();
  child_ = is_child_ ? load_genome(e.child()) : GenomeRecord{};
  tau_ = e.tau();
  ticks_ = e.ticks();
  plants_ = e.plants();
  initial_next_ = in.initial_next();
  next_serial_ = in.next_serial();
  has_last_fitness_ = in.has_last_fitness();
  last_fitness_ = in.last_fitness();
  completed_ = in.completed_evaluations();
  children_made_ = in.children_made();
  children_accepted_ = in.children_accepted();
  controller_.set_weights(current_genome().genes);
  return "";
}

}  // namespace swarm::robot
