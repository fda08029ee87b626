#pragma once
// How a campaign's runs are executed: a job (runs [start, end) of (scenario, seed)) and a sink
// that takes each row as it is done. Worker processes (fork, worker_processes.cpp), worker
// threads in this process (worker_threads.cpp), or MPI ranks (campaign_mpi.cpp) run the job;
// run_campaign writes the rows in run order whatever executes them.

#include <csignal>
#include <cstdint>
#include <functional>
#include <string>

#include "mc/runs_table.hpp"
#include "scenario/scenario.hpp"

namespace mast {

/// Runs [start, end) of a campaign (seed), on `workers` workers (>= 1).
struct WorkerJob {
  const Scenario* scenario = nullptr;
  std::uint64_t seed = 1;
  const RunsLayout* layout = nullptr;
  std::int64_t start = 0, end = 0;
  int workers = 1;
  /// A stop request (CampaignOptions::stop): no new run starts, the runs in progress finish.
  const volatile std::sig_atomic_t* stop = nullptr;
};

/// Takes the row of run `run` (a runs.csv line without its newline), on the thread that called
/// the executor; returns false to cancel the campaign at once (the rows that arrive after are
/// not delivered).
using RowSink = std::function<bool(std::int64_t run, std::string line)>;

/// Runs a job, delivering every row to the sink; returns when every worker has stopped: true
/// when they stopped early on a stop request of their own (an MPI rank's SIGINT), which the
/// campaign then takes as an interruption. Throws std::runtime_error when a worker fails.
using CampaignExecutor = std::function<bool(const WorkerJob&, const RowSink&)>;

/// Worker processes (fork), worker w running start + w, start + w + n, ...; rows come back over
/// pipes. A cancel ends the workers at once (SIGTERM). Each worker dies with its parent
/// (PR_SET_PDEATHSIG, and it checks its pipe before every run) and does not keep the parent's
/// directory locks.
void run_worker_processes(const WorkerJob& job, const RowSink& sink);

/// Worker threads in this process, each with its own Simulation (one ODE world), taking the
/// next run from a shared counter. A cancel or a stop lets the runs in progress finish (a
/// thread cannot be ended), without delivering their rows after a cancel.
void run_worker_threads(const WorkerJob& job, const RowSink& sink);

bool stop_requested(const volatile std::sig_atomic_t* stop);

}  // namespace mast
