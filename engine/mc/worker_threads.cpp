// A campaign's worker threads: each owns a RunSimulator (one Simulation, one ODE world, ODE's
// per-thread data allocated in the thread); rows are handed to the calling thread, which
// delivers them.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "mc/campaign_workers.hpp"

namespace mast {

void run_worker_threads(const WorkerJob& job, const RowSink& sink) {
  std::atomic<std::int64_t> next{job.start};
  // set by the calling thread only (a stop request, a cancel, an error): no run starts after it
  std::atomic<bool> halt{false};
  std::mutex m;
  std::condition_variable cv;
  std::deque<std::pair<std::int64_t, std::string>> rows;  // guarded by m
  std::exception_ptr error;                                // guarded by m
  int finished = 0;                                        // guarded by m

  auto work = [&] {
    try {
      RunSimulator runner(*job.layout);
      while (!halt.load()) {
        const std::int64_t i = next.fetch_add(1);
        if (i >= job.end) break;
        std::string line = runner.run(*job.scenario, job.seed, i).line;
        const std::lock_guard<std::mutex> g(m);
        rows.emplace_back(i, std::move(line));
        cv.notify_one();
      }
    } catch (...) {
      const std::lock_guard<std::mutex> g(m);
      if (!error) error = std::current_exception();
    }
    const std::lock_guard<std::mutex> g(m);
    ++finished;
    cv.notify_one();
  };
  const int n = std::max(1, job.workers);
  std::vector<std::thread> threads;
  threads.reserve(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) threads.emplace_back(work);

  bool cancelled = false;
  std::exception_ptr sink_error;
  std::unique_lock<std::mutex> lock(m);
  for (;;) {
    // a stop request is looked at every 50 ms (it is set by a signal handler)
    cv.wait_for(lock, std::chrono::milliseconds(50),
                [&] { return !rows.empty() || finished == n; });
    if (stop_requested(job.stop) || error) halt.store(true);
    while (!rows.empty()) {
      auto [run, line] = std::move(rows.front());
      rows.pop_front();
      if (cancelled || sink_error) continue;
      lock.unlock();
      try {
        cancelled = !sink(run, std::move(line));
      } catch (...) {
        sink_error = std::current_exception();
      }
      lock.lock();
      if (cancelled || sink_error) halt.store(true);
    }
    if (finished == n && rows.empty()) break;
  }
  lock.unlock();
  for (std::thread& t : threads) t.join();
  if (sink_error) std::rethrow_exception(sink_error);
  if (error) std::rethrow_exception(error);
}

}  // namespace mast
