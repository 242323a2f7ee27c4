#include "sweep/sweep_plan.h"

#include "util/text.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/output_file.h"
#include "monitor/run_folder.h"
#include "monitor/run_outputs.h"

namespace swarm::sweep {
namespace {
namespace fs = std::filesystem;

// Large enough for any sensible grid, small enough that a typo ("1-1000000000")
// is refused instead of filling memory.
constexpr uint64_t kMaxSeeds = 100000;

std::vector<std::string> split_commas(const std::string& text) { return util::split(text, ','); }

template <typename T>
void push_unique(std::vector<T>* v, const T& x) {
  if (std::find(v->begin(), v->end(), x) == v->end()) v->push_back(x);
}

}  // namespace

std::string run_name(const RunSpec& r) {
  return r.scenario + " tau-" + monitor::tau_label(r.tau) + " seed-" + std::to_string(r.seed);
}

std::string parse_seeds(const std::string& text, std::vector<uint64_t>* out) {
  out->clear();
  if (util::trim(text).empty()) return "empty seed list (e.g. 1-5 or 1,2,7)";
  for (const std::string& part : split_commas(text)) {
    if (part.empty()) return "seed list '" + text + "' has an empty item";
    const auto dash = part.find('-');
    uint64_t lo = 0, hi = 0;
    if (dash == std::string::npos) {
      if (!util::parse_u64(part, &lo)) return "seed '" + part + "' is not a non-negative integer";
      hi = lo;
    } else {
      const std::string a = util::trim(part.substr(0, dash)), b = util::trim(part.substr(dash + 1));
      if (!util::parse_u64(a, &lo) || !util::parse_u64(b, &hi)) {
        return "seed range '" + part + "' is not of the form FIRST-LAST (e.g. 1-5)";
      }
      if (hi < lo) return "seed range '" + part + "' runs backwards";
    }
    if (hi - lo >= kMaxSeeds) {
      return "seed range '" + part + "' has more than " + std::to_string(kMaxSeeds) + " seeds";
    }
    for (uint64_t s = lo;; ++s) {
      push_unique(out, s);
      if (s == hi) break;
    }
    if (out->size() > kMaxSeeds) return "more than " + std::to_string(kMaxSeeds) + " seeds";
  }
  return "";
}

std::string parse_scenarios(const std::string& text, std::vector<std::string>* out) {
  out->clear();
  if (util::trim(text).empty()) return "empty scenario list (e.g. season1,dynamic123 or all)";
  for (const std::string& part : split_commas(text)) {
    if (part.empty()) return "scenario list '" + text + "' has an empty item";
    if (part == "static" || part == "all") {
      for (const auto& s : kStaticScenarios) push_unique(out, s);
    }
    if (part == "dynamic" || part == "all") {
      for (const auto& s : kDynamicScenarios) push_unique(out, s);
    }
    if (part == "static" || part == "dynamic" || part == "all") continue;
    if (part.find_first_of("/ \t") != std::string::npos || part == "." || part == "..") {
      return "scenario '" + part + "' is not a name (a file <scenario-dir>/<name>.txtpb)";
    }
    push_unique(out, part);
  }
  return "";
}

std::string parse_taus(const std::string& text, std::vector<std::string>* out) {
  out->clear();
  if (util::trim(text).empty()) return "empty tau list (e.g. 64,256,adaptive)";
  for (const std::string& part : split_commas(text)) {
    if (part == "adaptive") {
      push_unique(out, part);
      continue;
    }
    uint64_t t = 0;
    if (!util::parse_u64(part, &t) || t == 0) {
      return "tau '" + part + "' is neither 'adaptive' nor a positive number of ticks";
    }
    push_unique(out, std::to_string(t));
  }
  return "";
}

std::string check_scenarios(const SweepDef& def) {
  std::string missing;
  for (const auto& s : def.scenarios) {
    if (!fs::is_regular_file(fs::path(def.scenario_dir) / (s + ".txtpb"))) {
      if (!missing.empty()) missing += ", ";
      missing += s;
    }
  }
  if (missing.empty()) return "";
  return "no scenario file for " + missing + " in " + def.scenario_dir +
         " (expected <name>.txtpb; see --scenario-dir)";
}

std::vector<std::string> scenario_dir_candidates(const std::string& exe_dir) {
  const fs::path exe = fs::absolute(exe_dir);
  std::vector<std::string> c = {
      fs::absolute("launch/scenarios").lexically_normal().string(),
      (exe / ".." / ".." / "launch" / "scenarios").lexically_normal().string(),
  };
  std::ifstream cache(exe / ".." / "CMakeCache.txt");
  const std::string key = "CMAKE_HOME_DIRECTORY:INTERNAL=";
  for (std::string line; std::getline(cache, line);) {
    if (line.rfind(key, 0) == 0) {
      c.push_back((fs::path(line.substr(key.size())) / "launch" / "scenarios")
                      .lexically_normal()
                      .string());
      break;
    }
  }
  return c;
}

std::vector<RunSpec> expand_grid(const SweepDef& def) {
  std::vector<RunSpec> runs;
  for (const auto& scenario : def.scenarios) {
    for (const auto& tau : def.taus) {
      for (uint64_t seed : def.seeds) {
        RunSpec r;
        r.scenario = scenario;
        r.tau = tau;
        r.seed = seed;
        r.dir = (fs::path(def.out) / scenario /
                 (monitor::kTauDirPrefix + monitor::tau_label(tau)) /
                 (monitor::kSeedDirPrefix + std::to_string(seed)))
                    .string();
        runs.push_back(r);
      }
    }
  }
  return runs;
}

std::vector<std::string> build_command(const SweepDef& def, const RunSpec& run, bool resume) {
  std::vector<std::string> argv = {
      def.runner,
      "--config",
      (fs::path(def.scenario_dir) / (run.scenario + ".txtpb")).string(),
      "--tau",
      run.tau,
      "--seed",
      std::to_string(run.seed),
  };
  if (def.ticks > 0) {
    argv.push_back("--ticks");
    argv.push_back(std::to_string(def.ticks));
  }
  for (const auto& [flag, value] : {std::pair{"--evaluations", def.evaluations},
                                    std::pair{"--compress", def.compress}}) {
    if (value.empty()) continue;
    argv.push_back(flag);
    argv.push_back(value);
  }
  argv.push_back("--out");
  argv.push_back(run.dir);
  argv.push_back("--quiet");
  if (resume) argv.push_back("--resume");
  return argv;
}

std::string shell_quote(const std::string& word) {
  const bool safe =
      !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
        return std::isalnum(c) || std::strchr("_./:=+-,@%", c) != nullptr;
      });
  if (safe) return word;
  std::string q = "'";
  for (char c : word) {
    if (c == '\'') {
      q += "'\"'\"'";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string shell_join(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) {
    if (!s.empty()) s += ' ';
    s += shell_quote(a);
  }
  return s;
}

std::string shell_line(const SweepDef& def, const RunSpec& run, bool resume) {
  const std::string log = (fs::path(run.dir) / monitor::kRunLogFile).string();
  return "mkdir -p " + shell_quote(run.dir) + " && " + shell_join(build_command(def, run, resume)) +
         " >>" + shell_quote(log) + " 2>&1";
}

Plan plan_sweep(const SweepDef& def) {
  Plan plan;
  for (const RunSpec& run : expand_grid(def)) {
    ++plan.total;
    const monitor::RunFolderInfo info = monitor::inspect_run_folder(run.dir);
    if (info.state == monitor::RunFolder::kComplete) {
      ++plan.skipped;
      if (def.ticks > 0 && info.ticks_planned != def.ticks) {
        plan.warnings.push_back(run_name(run) + ": complete with " +
                                std::to_string(info.ticks_planned) + " ticks, not " +
                                std::to_string(def.ticks) +
                                "; skipped (remove " + run.dir + " to run it again)");
      }
      continue;
    }
    const bool resume = info.state == monitor::RunFolder::kPartial;
    if (resume) ++plan.resumed;
    plan.pending.push_back({run, resume});
  }
  return plan;
}

std::string print_commands(const SweepDef& def, const Plan& plan) {
  std::string s;
  for (const auto& p : plan.pending) s += shell_line(def, p.spec, p.resume) + "\n";
  return s;
}

std::string slurm_script(const SweepDef& def, const Plan& plan) {
  const size_t n = plan.pending.size();
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# Generated by swarm_sweep: " << n << " pending runs of the grid under " << def.out
    << ",\n"
    << "# one per array index. Submit with: sbatch <this file>. A run stopped by the\n"
    << "# time limit checkpoints; run swarm_sweep --slurm again to get a script that\n"
    << "# resumes it (complete runs are left out).\n"
    << "#SBATCH --job-name=swarm-sweep\n"
    << "#SBATCH --array=0-" << (n == 0 ? 0 : n - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (fs::path(def.out) / "slurm-%A_%a.out").string() << "\n"
    << "set -eu\n"
    << "case \"${SLURM_ARRAY_TASK_ID:?not running as a SLURM array job}\" in\n";
  for (size_t i = 0; i < n; ++i) {
    o << "  " << i << ") " << shell_line(def, plan.pending[i].spec, plan.pending[i].resume)
      << " ;;\n";
  }
  o << "  *) echo \"no run for array index $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\n"
    << "esac\n";
  return o.str();
}

std::string load_sweep_def(const util::Flags& flags, const std::string& exe_dir, SweepDef* def) {
  def->out = fs::absolute(flags.get("out")).lexically_normal().string();
  if (auto e = parse_scenarios(flags.get("scenarios", "all"), &def->scenarios); !e.empty()) {
    return "--scenarios: " + e;
  }
  if (auto e = parse_taus(flags.get("taus", kDefaultTaus), &def->taus); !e.empty()) {
    return "--taus: " + e;
  }
  if (auto e = parse_seeds(flags.get("seeds", kDefaultSeeds), &def->seeds); !e.empty()) {
    return "--seeds: " + e;
  }
  if (flags.has("ticks") && (!util::parse_u64(flags.get("ticks"), &def->ticks) || def->ticks == 0)) {
    return "--ticks: '" + flags.get("ticks") + "' is not a positive number of ticks";
  }
  monitor::EvaluationRows rows;
  def->evaluations = flags.get("evaluations");
  if (!def->evaluations.empty() && !monitor::parse_evaluation_rows(def->evaluations, &rows)) {
    return "--evaluations: '" + def->evaluations + "' is not all, children or none";
  }
  util::Compression compress;
  def->compress = flags.get("compress");
  if (!def->compress.empty() && !util::parse_compression(def->compress, &compress)) {
    return "--compress: '" + def->compress + "' is not none or zstd";
  }
  def->jobs = static_cast<int>(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
  if (flags.has("jobs")) {
    uint64_t j = 0;
    if (!util::parse_u64(flags.get("jobs"), &j) || j < 1 || j > 4096) {
      return "--jobs: '" + flags.get("jobs") + "' is not a positive number";
    }
    def->jobs = static_cast<int>(j);
  }
  def->runner = fs::absolute(flags.has("runner") ? fs::path(flags.get("runner"))
                                                  : fs::path(exe_dir) / "swarm_run")
                    .lexically_normal()
                    .string();
  if (flags.has("scenario-dir")) {
    def->scenario_dir = fs::absolute(flags.get("scenario-dir")).lexically_normal().string();
  } else {
    std::string tried;
    for (const auto& c : scenario_dir_candidates(exe_dir)) {
      std::error_code ec;
      if (fs::is_directory(c, ec)) {
        def->scenario_dir = c;
        break;
      }
      tried += (tried.empty() ? "" : ", ") + c;
    }
    if (def->scenario_dir.empty()) {
      return "no scenario folder found (tried " + tried + "); give --scenario-dir";
    }
  }
  return check_scenarios(*def);
}

std::string describe(const SweepDef& def, const Plan& plan) {
  return std::to_string(plan.total) + " runs in the grid: " + std::to_string(plan.skipped) + " complete (skipped), " +
         std::to_string(plan.resumed) + " to resume, " + std::to_string(plan.pending.size() - plan.resumed) +
         " to start; " + std::to_string(def.jobs) + " at a time; runner " + def.runner;
}

}  // namespace swarm::sweep
