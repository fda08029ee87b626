// A campaign's worker processes: fork, one pipe per worker, rows read with poll.

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "mc/campaign_workers.hpp"
#include "mc/dir_lock.hpp"

namespace mast {

namespace {

// a worker process's stop request: SIGINT (from the terminal, or forwarded by the parent)
volatile std::sig_atomic_t g_worker_stop = 0;
extern "C" void on_worker_interrupt(int) { g_worker_stop = 1; }

// true when the parent is gone: the worker's pipe has no reader any more, or the worker was
// re-parented (the parent died before PR_SET_PDEATHSIG took effect)
bool parent_gone(int fd, pid_t parent) {
  if (getppid() != parent) return true;
  pollfd p{fd, POLLOUT, 0};
  return poll(&p, 1, 0) > 0 && (p.revents & (POLLERR | POLLHUP)) != 0;
}

// the worker's side: runs w, w + n, ... of the job, each row written to fd
[[noreturn]] void worker_main(const WorkerJob& job, int w, int fd, pid_t parent,
                              const sigset_t& saved) {
  // killed with the parent (SIGKILL of the parent leaves no worker running)
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (parent_gone(fd, parent)) _exit(3);
  struct sigaction sa {};
  sa.sa_handler = on_worker_interrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  // a cancel ends a worker at once (whatever handler the parent had)
  signal(SIGTERM, SIG_DFL);
  sigprocmask(SIG_SETMASK, &saved, nullptr);
  close_dir_locks_after_fork();
  RunSimulator runner(*job.layout);
  for (std::int64_t i = job.start + w; i < job.end; i += job.workers) {
    if (g_worker_stop || stop_requested(job.stop)) break;
    if (parent_gone(fd, parent)) _exit(3);
    const std::string line = runner.run(*job.scenario, job.seed, i).line + "\n";
    size_t off = 0;
    while (off < line.size()) {
      const ssize_t k = write(fd, line.data() + off, line.size() - off);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) _exit(2);
      off += static_cast<size_t>(k);
    }
  }
  close(fd);
  _exit(0);
}

}  // namespace

bool stop_requested(const volatile std::sig_atomic_t* stop) {
  return stop != nullptr && *stop != 0;
}

// A stop request (*stop, or SIGINT in a worker) lets every worker finish its current run and
// start no other; the parent forwards its own request to the workers as SIGINT.
void run_worker_processes(const WorkerJob& job, const RowSink& deliver) {
  const int n = job.workers;
  const volatile std::sig_atomic_t* stop = job.stop;
  std::fflush(nullptr);
  std::vector<pid_t> pids;
  std::vector<int> fds;
  const pid_t parent = getpid();
  // SIGINT stays blocked from before the fork until the worker has its own handler
  sigset_t block, saved;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigprocmask(SIG_BLOCK, &block, &saved);
  for (int w = 0; w < n; ++w) {
    int p[2];
    if (pipe(p) != 0) {
      sigprocmask(SIG_SETMASK, &saved, nullptr);
      throw std::runtime_error("cannot create a pipe for a worker");
    }
    const pid_t pid = fork();
    if (pid < 0) {
      sigprocmask(SIG_SETMASK, &saved, nullptr);
      throw std::runtime_error("cannot start a worker process");
    }
    if (pid == 0) {
      close(p[0]);
      for (int fd : fds) close(fd);
      worker_main(job, w, p[1], parent, saved);
    }
    close(p[1]);
    pids.push_back(pid);
    fds.push_back(p[0]);
  }
  sigprocmask(SIG_SETMASK, &saved, nullptr);
  bool forwarded = false;
  std::vector<std::string> buf(fds.size());
  std::vector<bool> open(fds.size(), true);
  size_t n_open = fds.size();
  std::string error;
  bool cancelled = false;  // deliver said stop (CampaignOptions::keep_going)
  while (n_open > 0 && !cancelled) {
    if (!forwarded && stop_requested(stop)) {
      for (pid_t pid : pids) kill(pid, SIGINT);
      forwarded = true;
    }
    std::vector<pollfd> pf;
    std::vector<size_t> which;
    for (size_t i = 0; i < fds.size(); ++i)
      if (open[i]) {
        pf.push_back({fds[i], POLLIN, 0});
        which.push_back(i);
      }
    if (poll(pf.data(), pf.size(), -1) < 0) {
      if (errno == EINTR) continue;
      error = "poll failed";
      break;
    }
    for (size_t j = 0; j < pf.size(); ++j) {
      if (!(pf[j].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const size_t i = which[j];
      char chunk[1 << 16];
      const ssize_t k = read(fds[i], chunk, sizeof chunk);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) {
        close(fds[i]);
        open[i] = false;
        --n_open;
        continue;
      }
      buf[i].append(chunk, static_cast<size_t>(k));
      size_t nl;
      while ((nl = buf[i].find('\n')) != std::string::npos) {
        std::string line = buf[i].substr(0, nl);
        buf[i].erase(0, nl + 1);
        const std::int64_t run = std::stoll(line.substr(0, line.find(',')));
        if (error.empty() && !cancelled) {
          try {
            cancelled = !deliver(run, std::move(line));
          } catch (const std::exception& e) {
            error = e.what();
          }
        }
      }
    }
    if (!error.empty()) break;
  }
  for (size_t i = 0; i < fds.size(); ++i)
    if (open[i]) close(fds[i]);
  for (pid_t pid : pids) {
    int status = 0;
    if (!error.empty() || cancelled) kill(pid, SIGTERM);
    waitpid(pid, &status, 0);
    if (error.empty() && !cancelled && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      error = "a worker process died (" +
              (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                   : "exit " + std::to_string(WEXITSTATUS(status))) + ")";
  }
  if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace mast
