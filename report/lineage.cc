#include "report/lineage.h"

#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <unordered_set>

#include "report/evaluation_rows.h"

namespace swarm::report {
namespace {

struct Accum {
  uint64_t children = 0;
  double child_sum = 0.0;
  uint64_t accepted = 0;
  double accepted_sum = 0.0;
  std::unordered_set<uint64_t> pool;
  double pool_sum = 0.0;
  double parent_sum = 0.0;
  uint64_t parents = 0;
};

struct Genome {
  double log_tau = 0.0;
  int64_t birth_bin = -1;  // the bin of its child row; -1 for initial genomes
  bool accepted = false;   // re-evaluated at least once
};

}  // namespace

std::string tau_selection(const std::function<bool(std::string&)>& next_line,
                          const std::string& file, uint64_t bin_ticks,
                          std::vector<TauSelectionBin>* out) {
  out->clear();
  if (bin_ticks == 0) return file + ": the bin width must be > 0 ticks";
  EvaluationReader in(next_line, file, kTickColumn | kTauColumn | kIsChildColumn | kGenomeColumn | kParentColumns);
  if (std::string e = in.read_header(); !e.empty()) return e;
  std::unordered_map<uint64_t, Genome> genomes;
  std::vector<Accum> bins;
  EvaluationRow row;
  while (in.next(&row)) {
    const uint64_t tick = row.tick, tau = row.tau, id = row.genome_id, pa = row.parent_a, pb = row.parent_b;
    const bool child = row.is_child;
    const double lt = std::log2(static_cast<double>(tau));
    const size_t b = static_cast<size_t>(tick / bin_ticks);
    if (bins.size() <= b) bins.resize(b + 1);
    Accum& a = bins[b];
    Genome& g = genomes.try_emplace(id, Genome{lt, -1, false}).first->second;
    if (!child) {
      g.accepted = true;
      if (a.pool.insert(id).second) a.pool_sum += g.log_tau;
      continue;
    }
    g.birth_bin = static_cast<int64_t>(b);
    ++a.children;
    a.child_sum += lt;
    for (uint64_t p : {pa, pb}) {
      auto it = genomes.find(p);
      if (it == genomes.end()) continue;  // never evaluated in this file: not counted
      a.parent_sum += it->second.log_tau;
      ++a.parents;
    }
  }
  if (!in.error().empty()) return in.error();
  for (const auto& [id, g] : genomes) {
    if (g.birth_bin < 0 || !g.accepted) continue;
    Accum& a = bins[static_cast<size_t>(g.birth_bin)];
    ++a.accepted;
    a.accepted_sum += g.log_tau;
  }
  for (size_t b = 0; b < bins.size(); ++b) {
    const Accum& a = bins[b];
    TauSelectionBin r;
    r.start_tick = b * bin_ticks;
    r.end_tick = (b + 1) * bin_ticks;
    r.children = a.children;
    r.accepted = a.accepted;
    r.pool_genomes = a.pool.size();
    const auto mean = [](double sum, uint64_t n) { return n ? sum / static_cast<double>(n) : 0.0; };
    const double pool = mean(a.pool_sum, a.pool.size());
    const double parent = mean(a.parent_sum, a.parents);
    const double child = mean(a.child_sum, a.children);
    const double acc = mean(a.accepted_sum, a.accepted);
    if (!a.pool.empty()) r.pool_tau = std::exp2(pool);
    if (a.parents) r.parent_tau = std::exp2(parent);
    if (a.children) r.child_tau = std::exp2(child);
    if (a.accepted) r.accepted_tau = std::exp2(acc);
    if (!a.pool.empty() && a.parents) r.tournament_octaves = parent - pool;
    if (a.accepted) r.replacement_octaves = acc - child;
    out->push_back(r);
  }
  return "";
}

std::string tau_selection_table(const std::vector<TauSelectionBin>& bins) {
  std::string s =
      "| ticks | pool | pool tau | parents' tau | tournament (octaves) | children | "
      "children's tau | accepted | accepted tau | replacement (octaves) |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char buf[320];
  for (const TauSelectionBin& b : bins) {
    std::snprintf(buf, sizeof buf,
                  "| %.2fM-%.2fM | %llu | %.0f | %.0f | %+.3f | %llu | %.0f | %llu | %.0f | %+.3f |\n",
                  b.start_tick / 1e6, b.end_tick / 1e6,
                  static_cast<unsigned long long>(b.pool_genomes), b.pool_tau, b.parent_tau,
                  b.tournament_octaves, static_cast<unsigned long long>(b.children), b.child_tau,
                  static_cast<unsigned long long>(b.accepted), b.accepted_tau,
                  b.replacement_octaves);
    s += buf;
  }
  return s;
}

}  // namespace swarm::report
