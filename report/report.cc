#include "report/report.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <vector>

#include "util/file_io.h"
#include "report/gnuplot_figures.h"
#include "report/results.h"
#include "report/results_render.h"
#include "report/run_set.h"

namespace swarm::report {
namespace fs = std::filesystem;

std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    // An empty PATH entry is the current folder. (push_back: GCC 12 warns
    // falsely, -Wrestrict, on assigning "." here.)
    if (dir.empty()) dir.push_back('.');
    const std::string p = (fs::path(dir) / name).string();
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p;
  }
  return "";
}

namespace {

// Runs argv in `cwd` with stdout and stderr appended to `log_path` (or
// discarded if empty); returns the exit status, or -1 if it did not exit.
int run_program(const std::vector<std::string>& args, const std::string& cwd,
                const std::string& log_path) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int out = log_path.empty()
                      ? ::open("/dev/null", O_WRONLY | O_CLOEXEC)
                      : ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  const pid_t pid = ::fork();
  if (pid < 0) {
    if (out >= 0) ::close(out);
    return -1;
  }
  if (pid == 0) {
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    if (out >= 0) {
      ::dup2(out, 1);
      ::dup2(out, 2);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  if (out >= 0) ::close(out);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int write_report(const ReportOptions& opt, std::ostream& log) {
  RunSet set = load_runs(opt.runs);
  if (set.runs.empty()) {
    log << "swarm_report: no runs found under " << opt.runs
        << " (expected <scenario>/tau-<label>/seed-<S>/summary.json)\n";
    for (const auto& n : set.notes) log << "  " << n << "\n";
    return 1;
  }
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  if (ec) {
    log << "swarm_report: cannot create " << opt.out << ": " << ec.message() << "\n";
    return 1;
  }
  Results res = summarise(set.runs);
  res.runs_root = opt.runs;
  std::vector<std::string> notes = set.notes;
  notes.insert(notes.end(), res.notes.begin(), res.notes.end());

  // Figures: data and script always, the PNG if gnuplot works.
  std::string figure_note;
  const std::string gnuplot = find_program(opt.gnuplot);
  std::string terminal = "pngcairo";
  if (gnuplot.empty()) {
    figure_note = "Figures were skipped: gnuplot (" + opt.gnuplot +
                  ") was not found. Their data and scripts are in this folder: install gnuplot "
                  "and run `gnuplot fig_<name>.gp` here.";
  } else if (run_program({gnuplot, "-e", "set terminal pngcairo"}, "", "") != 0) {
    terminal = "png";
  }
  std::vector<std::string> fig_notes;
  const std::vector<Figure> figs = make_figures(set.runs, res, terminal, &fig_notes);
  std::vector<std::string> drawn;
  std::vector<std::string> failed;
  const std::string gp_log = (fs::path(opt.out) / "gnuplot.log").string();
  if (!gnuplot.empty()) fs::remove(gp_log, ec);
  for (const Figure& f : figs) {
    for (const auto& [ext, content] : {std::pair{".dat", &f.data}, {".gp", &f.script}}) {
      if (auto e = util::write_file_atomically(opt.out, f.name + ext, *content); !e.empty()) {
        log << "swarm_report: " << e << "\n";
        return 1;
      }
    }
    if (gnuplot.empty()) continue;
    const fs::path png = fs::path(opt.out) / (f.name + ".png");
    fs::remove(png, ec);
    const int rc = run_program({gnuplot, f.name + ".gp"}, opt.out, gp_log);
    if (rc == 0 && fs::is_regular_file(png) && fs::file_size(png, ec) > 0) {
      drawn.push_back(f.name);
    } else {
      failed.push_back(f.name);
    }
  }
  if (!failed.empty()) {
    std::string list;
    for (const auto& n : failed) {
      if (!list.empty()) list += ", ";
      list += n;
    }
    figure_note = "gnuplot failed on " + std::to_string(failed.size()) + " of " +
                  std::to_string(figs.size()) + " figures (" + list +
                  "); see gnuplot.log. Their data and scripts are in this folder.";
  }
  notes.insert(notes.end(), fig_notes.begin(), fig_notes.end());
  res.notes = notes;

  const std::string md = render_markdown(res, drawn, figure_note);
  const std::string csv = render_csv(res);
  for (const auto& [name, content] : {std::pair{"results.md", &md}, {"results.csv", &csv}}) {
    if (auto e = util::write_file_atomically(opt.out, name, *content); !e.empty()) {
      log << "swarm_report: " << e << "\n";
      return 1;
    }
  }
  for (const auto& n : notes) log << "swarm_report: note: " << n << "\n";
  if (!figure_note.empty()) log << "swarm_report: warning: " << figure_note << "\n";
  log << "swarm_report: " << res.runs << " runs (" << res.incomplete << " incomplete) in "
      << res.scenarios.size() << " scenarios; wrote " << (fs::path(opt.out) / "results.md").string()
      << ", results.csv and " << drawn.size() << " of " << figs.size() << " figures\n";
  return 0;
}

}  // namespace swarm::report
