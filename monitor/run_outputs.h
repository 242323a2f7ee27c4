#pragma once
// The files of one run's folder (docs/design.md, "Data at rest and on the wire"): timeseries.csv (one row per
// sample), evaluations.csv (one row per evaluation report, or only the
// children's, or none; plain or zstd-compressed: OutputDef). A resumed run
// truncates each file back to the byte offset its checkpoint recorded, so no
// row is lost or duplicated (util/output_file.h).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/messages.h"
#include "util/output_file.h"
#include "monitor/swarm_metrics.h"
#include "monitor/view_file.h"

namespace swarm::monitor {

// Which evaluation reports get a row in evaluations.csv.
enum class EvaluationRows {
  kAll,       // every report: children and re-evaluations
  kChildren,  // is_child = 1 only: the lineage, half the rows
  kNone,      // no evaluations file
};
// "all", "children", "none".
const char* evaluation_rows_name(EvaluationRows r);
// false if `name` is none of them.
bool parse_evaluation_rows(const std::string& name, EvaluationRows* out);

// What a run writes (docs/experiments.md explains the defaults).
struct OutputDef {
  // Lineage (genome_id, parent_a, parent_b) needs only the children's rows;
  // re-evaluations are about half the rows (rho = 0.5) and matter only to
  // a study of the fitness noise, which can ask for "all".
  EvaluationRows evaluations = EvaluationRows::kChildren;
  // evaluations.csv only: timeseries.csv is small and read by people, and
  // view.pb.zst always compressed (a plain one would be 35 MB a million ticks
  // at view_every 100).
  util::Compression compress = util::Compression::kNone;
  // The arena every this many ticks into view.pb (monitor/view_file.h), for
  // swarm_view; 0: no view file. Only a one-process run writes views (over
  // DDS, swarm_inspect record takes the swarm_view topic).
  uint64_t view_every = 0;
  // Ticks [first, last] that get views; empty: every tick does.
  std::vector<std::pair<uint64_t, uint64_t>> view_spans{};
  // Whether the view of tick t goes into the file.
  bool wants_view(uint64_t t) const {
    if (view_every == 0 || t % view_every != 0) return false;
    if (view_spans.empty()) return true;
    for (const auto& [a, b] : view_spans) {
      if (t >= a && t <= b) return true;
    }
    return false;
  }
};

struct OutputOffsets {
  uint64_t timeseries = 0;
  uint64_t evaluations = 0;
  uint64_t view = 0;
};

class RunOutputs {
 public:
  RunOutputs() = default;
  ~RunOutputs();
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  // Creates `dir` if needed and opens the files `def` asks for fresh (with
  // headers), or, with `resume`, truncates them to `resume_at` and appends.
  // "" on success.
  std::string open(const std::string& dir, const OutputDef& def, bool resume,
                   const OutputOffsets& resume_at);
  // The view file, with its header (after open(); resumed as open() was).
  // "" on success.
  std::string open_view(const proto::ViewHeader& header);
  void write_sample(const Sample& s);
  void write_evaluation(const EvaluationReport& r);
  void write_view(const ArenaView& v) { view_.write(v); }
  bool writes_views() const { return view_.is_open(); }
  // Flushes to the OS (ending a zstd frame) and returns the current
  // offsets (for a checkpoint).
  OutputOffsets flush();
  void close();

  static std::string timeseries_header();
  static std::string evaluations_header();

 private:
  OutputDef def_;
  std::string dir_;
  bool resume_ = false;
  uint64_t view_at_ = 0;
  util::OutputFile timeseries_;
  util::OutputFile evaluations_;
  ViewWriter view_;
};

}  // namespace swarm::monitor
