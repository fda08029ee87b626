// The MPI campaign (campaign_mpi.hpp). Messages between rank 0 and a worker rank w:
//   0 -> w  kChunk (two int64: runs [a, b)), kStop (stop after the run in progress),
//           kFinish (the campaign is over: leave serve)
//   w -> 0  kRow (a runs.csv line), kStopped (one int: 1 when w was interrupted itself)
// A worker is sent up to two chunks ahead, so it never waits for rank 0 between chunks. When
// the runs are all handed out (or on a stop, a cancel or an error) rank 0 sends kStop; each
// worker answers kStopped after its last row (MPI keeps the order of one sender's messages);
// when every worker has, rank 0 sends kFinish. Every message is received, none is left over.

#include "mc/campaign_mpi.hpp"

#include <mpi.h>
#include <unistd.h>

#include <condition_variable>
#include <csignal>
#include <cstdio>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <exception>
#include <list>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace mast::mpi {

namespace {

enum Tag : int { kChunk = 1, kStop = 2, kFinish = 3, kRow = 4, kStopped = 5 };

bool g_released = false;  // rank 0: kFinish was sent

// Every rank of a job of more than one rank watches its parent, the launcher (mpirun or its
// daemon on this host, or Slurm's step daemon). A launcher killed with SIGKILL cannot tell its
// ranks, which Open MPI starts in process groups of their own; Open MPI 4.1's own lifeline ends
// them about 1.06 s later (measured), and until then rank 0 goes on appending rows and holding
// the directory's lock. With the watch every rank ends, as the rest of the job did, with
// SIGKILL within kParentPoll (measured: all gone 113-176 ms after the kill); runs.csv is then
// what --resume expects after a killed job. The watch makes no MPI call.
constexpr auto kParentPoll = std::chrono::milliseconds(100);
class ParentWatch {
 public:
  void start(pid_t parent, int rank) {
    parent_ = parent;
    rank_ = rank;
    thread_ = std::thread([this] { run(); });
  }
  void stop() {
    {
      const std::lock_guard<std::mutex> g(m_);
      stop_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(m_);
    while (!cv_.wait_for(lock, kParentPoll, [this] { return stop_; })) {
      if (getppid() == parent_) continue;
      std::fprintf(stderr, "mast mc: rank %d: the MPI launcher (process %d) is gone: this rank ends\n",
                   rank_, static_cast<int>(parent_));
      std::fflush(stderr);
      kill(getpid(), SIGKILL);
    }
  }
  pid_t parent_ = 0;
  int rank_ = 0;
  bool stop_ = false;
  std::mutex m_;
  std::condition_variable cv_;
  std::thread thread_;
};
ParentWatch g_parent_watch;

// A rank with nothing to do sleeps between polls (Open MPI's blocking calls spin): 500 us after
// something happened, doubling to 2 ms while nothing does. Workers are sent their next chunk
// ahead, so rank 0's poll delay never idles them; each wake-up costs CPU (bench: 50 us sleeps
// cost ~70 us of CPU per 0.26 ms run), so rank 0 wakes about once per row.
class Idle {
 public:
  void busy() { us_ = 500; }
  void wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(us_ * 2, 2000);
  }

 private:
  int us_ = 500;
};

void send_chunk(int w, std::int64_t a, std::int64_t b) {
  const std::int64_t ab[2] = {a, b};
  MPI_Send(ab, 2, MPI_INT64_T, w, kChunk, MPI_COMM_WORLD);
}

void send_empty(int w, int tag) { MPI_Send(nullptr, 0, MPI_BYTE, w, tag, MPI_COMM_WORLD); }

std::string receive_text(const MPI_Status& st) {
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string s(static_cast<size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return s;
}

// rank 0's side of a job; job == nullptr: nothing to run, only release the workers
bool coordinate(const WorkerJob* job, const RowSink* sink) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::int64_t end = job ? job->end : 0;
  std::mutex m;                                           // guards next, rows, local_*
  std::int64_t next = job ? job->start : 0;              // the next run to hand out
  std::deque<std::pair<std::int64_t, std::string>> rows;  // rank 0's own rows
  std::exception_ptr local_error;
  bool local_done = job == nullptr;
  std::atomic<bool> halt{job == nullptr};

  // runs for a worker: guided (a share of what is left, shrinking to 1), at most 16
  auto claim = [&](std::int64_t& a, std::int64_t& b) {
    const std::lock_guard<std::mutex> g(m);
    if (next >= end) return false;
    const std::int64_t c = std::clamp<std::int64_t>((end - next) / (4 * size), 1, 16);
    a = next;
    b = std::min(end, next + c);
    next = b;
    return true;
  };
  // rank 0 runs runs too, one at a time, on a thread (the main thread keeps MPI and the writer)
  std::thread local;
  if (job != nullptr)
    local = std::thread([&] {
      try {
        RunSimulator runner(*job->layout);
        while (!halt.load()) {
          std::int64_t i;
          {
            const std::lock_guard<std::mutex> g(m);
            if (next >= end) break;
            i = next++;
          }
          std::string line = runner.run(*job->scenario, job->seed, i).line;
          const std::lock_guard<std::mutex> g(m);
          rows.emplace_back(i, std::move(line));
        }
      } catch (...) {
        const std::lock_guard<std::mutex> g(m);
        local_error = std::current_exception();
      }
      const std::lock_guard<std::mutex> g(m);
      local_done = true;
    });

  struct Worker {
    std::int64_t outstanding = 0;  // runs handed out, rows not yet back
    std::int64_t chunk = 1;        // the size of its last chunk
    bool stop_sent = false, stopped = false;
  };
  std::vector<Worker> workers(static_cast<size_t>(size));
  auto feed = [&](int w) {
    std::int64_t a, b;
    if (halt.load() || !claim(a, b)) return false;
    send_chunk(w, a, b);
    workers[static_cast<size_t>(w)].outstanding += b - a;
    workers[static_cast<size_t>(w)].chunk = b - a;
    return true;
  };
  for (int w = 1; w < size; ++w)
    for (int k = 0; k < 2; ++k) feed(w);

  bool cancelled = false, interrupted = false;
  std::exception_ptr error;
  Idle idle;
  auto deliver = [&](std::int64_t run, std::string line) {
    if (cancelled || error) return;
    try {
      cancelled = !(*sink)(run, std::move(line));
    } catch (...) {
      error = std::current_exception();
    }
  };
  for (;;) {
    bool busy = false;
    int flag = 1;
    while (flag) {
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) break;
      busy = true;
      Worker& wk = workers[static_cast<size_t>(st.MPI_SOURCE)];
      if (st.MPI_TAG == kRow) {
        std::string line = receive_text(st);
        --wk.outstanding;
        const std::int64_t run = std::stoll(line.substr(0, line.find(',')));
        deliver(run, std::move(line));
        if (wk.outstanding <= wk.chunk && !wk.stop_sent) feed(st.MPI_SOURCE);
      } else if (st.MPI_TAG == kStopped) {
        int own = 0;
        MPI_Recv(&own, 1, MPI_INT, st.MPI_SOURCE, kStopped, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        wk.stopped = true;
        wk.stop_sent = true;  // it expects nothing but kFinish now
        if (own) interrupted = true;
      } else {
        // nothing else is sent to rank 0: take it, so that no message is left over
        receive_text(st);
      }
    }
    std::deque<std::pair<std::int64_t, std::string>> mine;
    bool mine_done;
    {
      const std::lock_guard<std::mutex> g(m);
      mine.swap(rows);
      mine_done = local_done;
      if (local_error && !error) error = local_error;
    }
    for (auto& [run, line] : mine) deliver(run, std::move(line));
    busy = busy || !mine.empty();
    if ((job && stop_requested(job->stop)) || cancelled || error || interrupted) halt.store(true);
    bool all_stopped = true;
    for (int w = 1; w < size; ++w) {
      Worker& wk = workers[static_cast<size_t>(w)];
      // stop it: on a halt, or when it has nothing left to run and there is nothing to give
      if (!wk.stop_sent && (halt.load() || (wk.outstanding == 0 && !feed(w)))) {
        send_empty(w, kStop);
        wk.stop_sent = true;
      }
      all_stopped = all_stopped && wk.stopped;
    }
    if (all_stopped && mine_done) {
      const std::lock_guard<std::mutex> g(m);
      if (rows.empty()) break;
    }
    if (busy)
      idle.busy();
    else
      idle.wait();
  }
  for (int w = 1; w < size; ++w) send_empty(w, kFinish);
  g_released = true;
  if (local.joinable()) local.join();
  if (error) std::rethrow_exception(error);
  return interrupted;
}

}  // namespace

bool available() { return true; }

Session::Session() {
  const pid_t parent = getppid();  // before MPI_Init: the launcher is alive while that runs
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  // a singleton (mast mc --mpi without a launcher) has no launcher to outlive
  if (size_ > 1) g_parent_watch.start(parent, rank_);
}

Session::~Session() {
  g_parent_watch.stop();
  MPI_Finalize();
}

void broadcast(std::string& s) {
  long long n = static_cast<long long>(s.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  s.resize(static_cast<size_t>(n));
  MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

int max_over_ranks(int v) {
  int out = v;
  MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

CampaignExecutor coordinator() {
  return [](const WorkerJob& job, const RowSink& sink) { return coordinate(&job, &sink); };
}

void abort_all(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

void release_workers() {
  if (!g_released) coordinate(nullptr, nullptr);
}

void serve(const Scenario& scenario, std::uint64_t seed, const RunsLayout& layout,
           const volatile std::sig_atomic_t* stop) {
  RunSimulator runner(layout);
  std::deque<std::pair<std::int64_t, std::int64_t>> chunks;
  std::list<std::pair<std::string, MPI_Request>> sends;  // rows in flight (buffers kept)
  bool stopping = false;
  int own = 0;
  Idle idle;
  auto reap = [&] {
    for (auto it = sends.begin(); it != sends.end();) {
      int done = 0;
      MPI_Test(&it->second, &done, MPI_STATUS_IGNORE);
      it = done ? sends.erase(it) : std::next(it);
    }
  };
  for (;;) {
    int flag = 1;
    while (flag) {
      MPI_Status st;
      MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) break;
      if (st.MPI_TAG == kChunk) {
        std::int64_t ab[2];
        MPI_Recv(ab, 2, MPI_INT64_T, 0, kChunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        chunks.emplace_back(ab[0], ab[1]);
      } else {
        MPI_Recv(nullptr, 0, MPI_BYTE, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        stopping = true;  // kStop (kFinish never comes before kStopped)
      }
    }
    if (!stopping && stop_requested(stop)) {
      stopping = true;
      own = 1;
    }
    if (stopping) break;
    reap();
    if (chunks.empty()) {
      idle.wait();
      continue;
    }
    idle.busy();
    const std::int64_t i = chunks.front().first++;
    if (chunks.front().first >= chunks.front().second) chunks.pop_front();
    sends.emplace_back(runner.run(scenario, seed, i).line, MPI_Request{});
    std::string& line = sends.back().first;
    MPI_Isend(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kRow, MPI_COMM_WORLD,
              &sends.back().second);
  }
  MPI_Send(&own, 1, MPI_INT, 0, kStopped, MPI_COMM_WORLD);
  // until kFinish: chunks and stops sent before rank 0 saw kStopped are taken and dropped
  for (;;) {
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    reap();
    if (!flag) {
      idle.wait();
      continue;
    }
    if (st.MPI_TAG == kChunk) {
      std::int64_t ab[2];
      MPI_Recv(ab, 2, MPI_INT64_T, 0, kChunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      continue;
    }
    MPI_Recv(nullptr, 0, MPI_BYTE, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (st.MPI_TAG == kFinish) break;
  }
  while (!sends.empty()) {
    reap();
    if (!sends.empty()) idle.wait();
  }
}

}  // namespace mast::mpi
