#include "report/run_commands.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <vector>

#include "monitor/run_folder.h"
#include "monitor/summary.h"
#include "report/lineage.h"
#include "report/phylogeny.h"
#include "report/spread.h"
#include "util/file_io.h"
#include "util/line_reader.h"
#include "util/text.h"

namespace swarm::report {
namespace {

// Reads RUN_DIR's evaluations.csv (or .csv.zst) through `read`, which takes
// the next-line function and the file's name and returns "" or why it
// failed. False (said on stderr) if the file cannot be opened or read.
bool read_evaluations(const std::string& run_dir, std::ostream& err_out,
                      const std::function<std::string(const std::function<bool(std::string&)>&,
                                                      const std::string&)>& read) {
  util::LineReader in;
  std::string err = in.open(run_dir + "/" + monitor::kEvaluationsFile);
  if (err.empty()) err = read([&](std::string& line) { return in.next(&line); }, in.path());
  if (err.empty()) err = in.error();
  if (!err.empty()) err_out << "swarm_report: " << err << "\n";
  return err.empty();
}

// The initial genomes per robot when summary.json does not say
// (robot_node/robot_def.h, EvolutionDef::mu).
constexpr uint32_t kDefaultMu = 3;

// mu and the swarm's size from the run's summary.json; a warning and
// (kDefaultMu, 0) without one.
void read_population(const std::string& run_dir, std::ostream& err, uint32_t* mu, uint32_t* robots) {
  *mu = kDefaultMu;
  *robots = 0;
  const std::string path = run_dir + "/" + monitor::kSummaryFile;
  std::string json, why = "no such file (a run still going, or stopped hard)";
  proto::RunSummary s;
  if (util::read_file(path, &json)) why = monitor::from_json(json, &s);
  if (why.empty() && !(s.config().has_evolution() && s.config().evolution().has_mu())) why = "no evolution.mu";
  if (!why.empty()) {
    err << "swarm_report: warning: " << path << ": " << why << "; initial genomes taken as serials 1.."
        << kDefaultMu << " (mu's default), and the roots are those the file names\n";
    return;
  }
  *mu = s.config().evolution().mu();
  *robots = s.robots() != 0 ? s.robots() : s.config().robots();
}

}  // namespace

int tau_selection_command(const std::string& run_dir, const std::string& bin_text, std::ostream& out,
                          std::ostream& err) {
  uint64_t bin = 0;
  if (!util::parse_u64(bin_text, &bin) || bin == 0) {
    err << "swarm_report: --bin-ticks must be a whole number > 0, got '" << bin_text << "'\n";
    return 2;
  }
  std::vector<TauSelectionBin> bins;
  const auto read = [&](const std::function<bool(std::string&)>& next, const std::string& file) {
    return tau_selection(next, file, bin, &bins);
  };
  if (!read_evaluations(run_dir, err, read)) return 1;
  out << tau_selection_table(bins);
  return 0;
}

int spread_command(const std::string& run_dir, const util::Flags& flags, std::ostream& out, std::ostream& err) {
  uint64_t every = 0, bin = 0, robots = 0;
  for (const std::string& why : {flags.whole_number("every-ticks", 10'000, 1, UINT64_MAX, &every, " ticks"),
                                 flags.whole_number("bin-ticks", 500'000, 1, UINT64_MAX, &bin, " ticks"),
                                 flags.whole_number("robots", 0, 0, 100'000, &robots, " robots (0: from the run)")}) {
    if (!why.empty()) {
      err << "swarm_report: " << why << "\n";
      return 2;
    }
  }
  std::vector<SpreadFounder> founders;
  const auto read = [&](const std::function<bool(std::string&)>& next, const std::string& file) {
    return genome_spread(next, file, static_cast<uint32_t>(robots), every, &founders);
  };
  if (!read_evaluations(run_dir, err, read)) return 1;
  if (!flags.has("csv")) {
    out << spread_table(founders, bin);
    return 0;
  }
  const auto ticks = [](uint64_t t) { return t == SpreadFounder::kNever ? "" : std::to_string(t); };
  out << "tick,robot,genome_id,reached,ticks_to_50,ticks_to_90\n";
  for (const auto& f : founders) {
    out << f.tick << "," << f.robot << "," << f.genome_id << "," << f.reached << "," << ticks(f.to_half) << ","
              << ticks(f.to_90) << "\n";
  }
  return 0;
}

int phylogeny_command(const std::string& run_dir, const std::string& out_file, std::ostream& out,
                      std::ostream& err) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) {
    err << "swarm_report: " << run_dir << ": no such run folder\n";
    return 1;
  }
  const std::string evaluations = run_dir + "/" + monitor::kEvaluationsFile;
  if (!fs::exists(evaluations, ec) && !fs::exists(evaluations + ".zst", ec)) {
    err << "swarm_report: " << evaluations << ": no such file (nor .zst): the run wrote no evaluations "
        << "(output evaluations \"none\"?)\n";
    return 1;
  }
  const std::string file = out_file.empty() ? run_dir + "/phylogeny.csv" : out_file;
  for (const std::string& in : {evaluations, evaluations + ".zst"}) {
    if (fs::exists(file, ec) && fs::exists(in, ec) && fs::equivalent(file, in, ec)) {
      err << "swarm_report: --out " << file << " is the run's evaluations file\n";
      return 2;
    }
  }
  uint32_t mu = 0, robots = 0;
  read_population(run_dir, err, &mu, &robots);
  Phylogeny tree(mu, robots);
  if (!read_evaluations(run_dir, err, [&](const NextLine& next, const std::string& f) { return tree.scan(next, f); })) {
    return 1;
  }
  const PhylogenyCounts& n = tree.counts();
  if (n.unknown != 0) {
    err << "swarm_report: warning: " << n.unknown << " parent(s) have no row of their own and are no initial "
        << "genome (first: " << tree.unknown().front() << "): the file lacks their child rows; written with "
        << "ancestor_list [none] and an empty origin_time\n";
  }
  const std::string tmp = file + ".tmp";
  std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
  if (!o) {
    err << "swarm_report: " << tmp << ": cannot create: " << std::strerror(errno) << "\n";
    return 1;
  }
  bool ok = read_evaluations(run_dir, err,
                             [&](const NextLine& next, const std::string& f) { return tree.write(next, f, o); });
  o.close();
  if (ok && !o) {
    err << "swarm_report: " << tmp << ": cannot write\n";
    ok = false;
  }
  if (ok) fs::rename(tmp, file, ec);
  if (ok && ec) err << "swarm_report: cannot rename " << tmp << " to " << file << ": " << ec.message() << "\n";
  if (!ok || ec) {
    fs::remove(tmp, ec);
    return 1;
  }
  out << "phylogeny: " << n.rows() << " rows (" << n.roots << " roots, " << n.children << " children, "
      << n.unknown << " parents without a row) -> " << file << "\n";
  return 0;
}

}  // namespace swarm::report
