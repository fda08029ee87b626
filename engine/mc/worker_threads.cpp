// A campaign's worker threads: each owns a RunSimulator (one Simulation, one ODE world, ODE's
// per-thread data allocated in the thread); rows are handed to the calling thread, which
// delivers them. A thread takes the next run index only while it is fewer than a window of
// runs ahead of the rows delivered, so the rows waiting stay bounded whatever the writer's
// speed, and a stop or a cancel leaves at most that window of runs behind it.

#include <algorithm>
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
  const int n = std::max(1, job.workers);
  const std::int64_t window = 4 * static_cast<std::int64_t>(n);
  std::mutex m;
  std::condition_variable rows_ready, room;
  // all guarded by m
  std::int64_t next = job.start;      // the next run to take
  std::int64_t delivered = 0;         // rows handed to the sink
  bool halt = false;                  // no run starts after it (stop, cancel, error)
  std::deque<std::pair<std::int64_t, std::string>> rows;
  std::exception_ptr error;
  int finished = 0;

  auto work = [&] {
    try {
      RunSimulator runner(*job.layout);
      for (;;) {
        std::int64_t i;
        {
          std::unique_lock<std::mutex> lock(m);
          room.wait(lock, [&] { return halt || next < job.start + delivered + window; });
          if (halt || next >= job.end) break;
          i = next++;
        }
        std::string line = runner.run(*job.scenario, job.seed, i).line;
        const std::lock_guard<std::mutex> g(m);
        rows.emplace_back(i, std::move(line));
        rows_ready.notify_one();
      }
    } catch (...) {
      const std::lock_guard<std::mutex> g(m);
      if (!error) error = std::current_exception();
    }
    const std::lock_guard<std::mutex> g(m);
    ++finished;
    rows_ready.notify_one();
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) threads.emplace_back(work);

  bool cancelled = false;
  std::exception_ptr sink_error;
  auto stop_all = [&] {
    halt = true;
    room.notify_all();
  };
  std::unique_lock<std::mutex> lock(m);
  for (;;) {
    // a stop request is also looked at every 50 ms (a signal handler sets it)
    rows_ready.wait_for(lock, std::chrono::milliseconds(50),
                        [&] { return !rows.empty() || finished == n; });
    if (stop_requested(job.stop) || error) stop_all();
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
      ++delivered;
      room.notify_all();
      if (cancelled || sink_error || stop_requested(job.stop)) stop_all();
    }
    if (finished == n && rows.empty()) break;
  }
  lock.unlock();
  for (std::thread& t : threads) t.join();
  if (sink_error) std::rethrow_exception(sink_error);
  if (error) std::rethrow_exception(error);
}

}  // namespace mast
