#include "report/run_commands.h"

#include <functional>
#include <ostream>
#include <vector>

#include "monitor/run_folder.h"
#include "report/lineage.h"
#include "report/spread.h"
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
  if (!util::parse_u64(flags.get("every-ticks", "10000"), &every) || every == 0 ||
      !util::parse_u64(flags.get("bin-ticks", "500000"), &bin) || bin == 0 ||
      !util::parse_u64(flags.get("robots", "0"), &robots) || robots > 100000) {
    err << "swarm_report: --every-ticks and --bin-ticks take whole numbers > 0, --robots a count\n";
    return 2;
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

}  // namespace swarm::report
