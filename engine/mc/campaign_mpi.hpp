#pragma once
// A campaign on MPI ranks (`mpirun -n K mast mc ... --mpi`): rank 0 owns the campaign directory
// (lock, resume, runs.csv in run order, mc_summary.json: run_campaign) and runs runs on a
// thread of its own; ranks 1..K-1 run the chunks of run indices that rank 0 hands out as they
// ask for work (guided: chunks shrink as the campaign nears its end) and send each row back as
// soon as it is done. Rows do not depend on who ran them, so runs.csv is byte-identical to
// `mast mc` with the same seed. Only the main thread of each rank calls MPI
// (MPI_THREAD_FUNNELED), and a rank that waits sleeps between polls rather than spinning.
//
// Built from campaign_mpi.cpp when CMake finds MPI, else from campaign_mpi_none.cpp, where
// available() is false and Session throws.

#include <csignal>
#include <cstdint>
#include <string>

#include "mc/campaign_workers.hpp"

namespace mast::mpi {

/// True when this build has MPI.
bool available();

/// MPI for the life of a command: MPI_Init_thread (MPI_THREAD_FUNNELED) when made,
/// MPI_Finalize when destroyed. Throws std::runtime_error when the build has no MPI.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

/// s as rank 0 has it, on every rank.
void broadcast(std::string& s);
/// The largest v of all ranks, on every rank.
int max_over_ranks(int v);

/// Rank 0's executor for run_campaign (CampaignOptions::executor): runs the job on every rank.
/// Returns true when a rank other than 0 was interrupted (SIGINT or SIGTERM there), which
/// stops the whole campaign as a stop request on rank 0 does.
CampaignExecutor coordinator();

/// Ranks 1..K-1: runs what rank 0 hands out, until rank 0 says the campaign is over. stop is
/// this rank's stop request (its SIGINT handler's flag): the run in progress finishes, its row
/// is sent, and the campaign stops.
void serve(const Scenario& scenario, std::uint64_t seed, const RunsLayout& layout,
           const volatile std::sig_atomic_t* stop);

/// Ends every rank at once (MPI_Abort) with that exit status: a rank that cannot go on.
[[noreturn]] void abort_all(int status);

/// Rank 0, when it ends without the coordinator having run (a refused directory, an error
/// before the first run): lets the other ranks leave serve(). A no-op once the coordinator ran.
void release_workers();

}  // namespace mast::mpi
