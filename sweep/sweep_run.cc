#include "sweep/sweep_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <thread>
#include <vector>

#include "util/text.h"
#include "monitor/run_folder.h"

namespace swarm::sweep {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = -1;
  size_t index = 0;
  Clock::time_point start;
};

// Creates the folder, opens run.log and forks the runner. Returns the pid, or
// -1 with `*why` set.
pid_t start_child(const SweepDef& def, const PendingRun& run, std::string* why) {
  std::error_code ec;
  fs::create_directories(run.spec.dir, ec);
  if (ec) {
    *why = "cannot create " + run.spec.dir + ": " + ec.message();
    return -1;
  }
  const std::string log_path = (fs::path(run.spec.dir) / monitor::kRunLogFile).string();
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) {
    *why = "cannot open " + log_path + ": " + std::strerror(errno);
    return -1;
  }
  const std::vector<std::string> args = build_command(def, run.spec, run.resume);
  const std::string header = "# swarm_sweep: " + shell_join(args) + "\n";
  (void)!::write(log, header.data(), header.size());

  // Everything the child needs is prepared before fork: after it, only
  // async-signal-safe calls until exec.
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string exec_error = "swarm_sweep: cannot execute " + def.runner + "\n";
  const pid_t parent = ::getpid();

  const pid_t pid = ::fork();
  if (pid < 0) {
    *why = std::string("fork failed: ") + std::strerror(errno);
    ::close(log);
    return -1;
  }
  if (pid == 0) {
    // If the sweep dies without forwarding a signal, the child still gets
    // SIGTERM (and checkpoints) instead of running on as an orphan.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(130);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(SIGINT, &dfl, nullptr);
    ::sigaction(SIGTERM, &dfl, nullptr);
    ::sigaction(SIGPIPE, &dfl, nullptr);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ::execv(argv[0], argv.data());
    (void)!::write(2, exec_error.data(), exec_error.size());
    ::_exit(127);
  }
  ::close(log);
  return pid;
}

}  // namespace

SweepResult run_sweep(const SweepDef& def, const Plan& plan, const std::atomic<bool>& stop,
                      std::ostream& progress, const std::string& resume_hint) {
  SweepResult result;
  const size_t n = plan.pending.size();
  const size_t jobs = static_cast<size_t>(std::max(1, def.jobs));
  std::vector<Child> running;
  size_t next = 0;
  size_t finished = 0;
  bool forwarded = false;

  auto line = [&](const PendingRun& run, const std::string& what) {
    ++finished;
    progress << "[" << finished << "/" << n << "] " << run_name(run.spec) << ": " << what
             << std::endl;
  };

  for (;;) {
    if (stop.load() && !forwarded) {
      for (const Child& c : running) ::kill(c.pid, SIGTERM);
      forwarded = true;
      progress << "swarm_sweep: stop requested: sent SIGTERM to " << running.size()
               << " running runs, waiting for them to checkpoint" << std::endl;
    }
    while (!stop.load() && running.size() < jobs && next < n) {
      const size_t i = next++;
      std::string why;
      const pid_t pid = start_child(def, plan.pending[i], &why);
      if (pid < 0) {
        ++result.failed;
        line(plan.pending[i], "failed to start: " + why);
        continue;
      }
      running.push_back({pid, i, Clock::now()});
    }
    if (running.empty() && (stop.load() || next >= n)) break;

    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t r = ::waitpid(it->pid, &status, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) {
        ++it;
        continue;
      }
      reaped = true;
      const PendingRun& run = plan.pending[it->index];
      const double secs = std::chrono::duration<double>(Clock::now() - it->start).count();
      const std::string took = util::format_duration(secs);
      const std::string log = (fs::path(run.spec.dir) / monitor::kRunLogFile).string();
      const bool asked_to_stop = stop.load();
      if (r < 0) {
        ++result.failed;
        line(run, std::string("failed: lost the child process (") + std::strerror(errno) +
                      "); log: " + log);
      } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        ++result.done;
        line(run, "done in " + took);
      } else if (asked_to_stop &&
                 ((WIFEXITED(status) && WEXITSTATUS(status) == 130) ||
                  (WIFSIGNALED(status) &&
                   (WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGINT)))) {
        ++result.stopped;
        line(run, "stopped after " + took + " (resumable)");
      } else if (WIFEXITED(status)) {
        ++result.failed;
        const int code = WEXITSTATUS(status);
        std::string what = "failed with exit code " + std::to_string(code);
        if (code == 2) what += " (refused: bad input)";
        if (code == 127) what += " (runner could not be executed)";
        if (code == 130) what += " (stopped by a signal from elsewhere; resumable)";
        line(run, what + " after " + took + "; log: " + log);
      } else {
        ++result.failed;
        line(run, "failed: killed by signal " + std::to_string(WTERMSIG(status)) + " after " +
                      took + "; log: " + log);
      }
      it = running.erase(it);
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  progress << "swarm_sweep: " << result.done << " done, " << plan.skipped
           << " skipped (complete), " << result.failed << " failed";
  if (result.stopped > 0 || stop.load()) progress << ", " << result.stopped << " stopped";
  progress << " (" << plan.total << " in the grid)" << std::endl;
  result.interrupted = stop.load();
  if (result.interrupted) {
    const size_t not_started = n - next;
    progress << "swarm_sweep: stopped on request; " << result.stopped
             << " runs checkpointed, " << not_started << " not started.";
    if (!resume_hint.empty()) {
      progress << " To resume, run the same command again:\n  " << resume_hint;
    }
    progress << std::endl;
  }
  return result;
}

}  // namespace swarm::sweep
