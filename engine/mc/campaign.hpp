#pragma once
// A Monte Carlo campaign: runs [run_begin, run_end) of (scenario, seed) on worker processes,
// streaming runs.csv in run order (a reorder buffer holds runs that finish early), so that an
// interrupted campaign loses only the runs in flight and resumes to the same bytes as an
// uninterrupted one, with any thread count. Then mc_summary.json. Shards (disjoint run ranges)
// merge into one campaign.
//
// DIR/campaign.json  scenario path and digest, seed, run range (written at the start)
// DIR/runs.csv       one row per run (mc/runs_table.hpp)
// DIR/mc_summary.json  statistics (see campaign_summary_json)

#include <csignal>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/text_digest.hpp"
#include "mc/campaign_workers.hpp"
#include "mc/runs_numbers.hpp"
#include "mc/runs_table.hpp"
#include "scenario/scenario.hpp"

namespace mast {

/// A campaign directory that --resume cannot continue: another seed, scenario (or an input it
/// reads), run range or runs.csv header.
class ResumeMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Progress of a campaign, reported after every row written.
struct CampaignProgress {
  /// Rows in runs.csv (including those kept from before a resume).
  std::int64_t done = 0;
  std::int64_t total = 0;
  /// Rows written by this invocation.
  std::int64_t ran_now = 0;
  std::int64_t collisions = 0;
  std::int64_t failures = 0;
  /// keep_going asked the campaign to stop.
  bool cancelled = false;
  /// The campaign stopped early on a request (CampaignOptions::stop): done < total.
  bool interrupted = false;
};

struct CampaignOptions {
  /// The scenario file (stored in campaign.json for replay) and a digest of its text.
  std::string scenario_path;
  std::string scenario_digest;
  std::uint64_t seed = 1;
  /// Runs [run_begin, run_end).
  std::int64_t run_begin = 0, run_end = 0;
  /// Workers (>= 1): 1 runs in this process; more fork worker processes (a worker can be ended
  /// at once on a cancel, and SIGINT reaches each worker's run loop), or start threads.
  int threads = 1;
  /// The workers are threads of this process, each with its own Simulation, instead of forked
  /// processes (the C ABI's MAST_MC_THREADS: a multi-threaded host should not fork). The same
  /// runs.csv; a cancel waits for the runs in progress (their rows are not written).
  bool worker_threads = false;
  /// Runs the job instead of the workers above (an MPI campaign: mc/campaign_mpi.hpp). May be
  /// empty.
  CampaignExecutor executor;
  /// The caller holds out_dir's DirLock (mc/dir_lock.hpp); otherwise run_campaign takes it and
  /// throws DirLockedError when another process holds it.
  bool caller_holds_lock = false;
  std::string out_dir;
  /// Continue the campaign in out_dir: keep its complete rows, run only the missing runs.
  bool resume = false;
  /// Called (under the writer's lock) after each row written; may be empty.
  std::function<void(const CampaignProgress&)> progress;
  /// Asked after each row written (after progress); false stops the campaign at once: the
  /// worker processes are ended, runs.csv keeps its header and the complete rows in run order
  /// (none of the runs in flight), no mc_summary.json is left (a stale one is removed), and
  /// the result says cancelled. A resume continues it. May be empty.
  std::function<bool(const CampaignProgress&)> keep_going;
  /// A stop request, set by the caller's signal handler (SIGINT): when *stop becomes non-zero,
  /// no new run starts, the runs in progress finish (worker processes are sent SIGINT, which
  /// they take as the same request), the rows that continue the run sequence are kept and
  /// mc_summary.json is written with "status": "partial"; --resume completes the campaign.
  /// nullptr: no stop requests.
  const volatile std::sig_atomic_t* stop = nullptr;
};

/// Runs the campaign, writes campaign.json, runs.csv and mc_summary.json; returns the final
/// counts (cancelled: stopped by keep_going, without mc_summary.json). Throws std::runtime_error on I/O errors or when --resume finds a different campaign.
CampaignProgress run_campaign(std::shared_ptr<const Scenario> scenario,
                              const CampaignOptions& opt);

/// campaign.json read back.
struct CampaignInfo {
  std::string scenario_path, scenario_digest;
  std::uint64_t seed = 0;
  std::int64_t run_begin = 0, run_end = 0;
};
/// Reads DIR/campaign.json; throws std::runtime_error.
CampaignInfo read_campaign_info(const std::string& dir);

/// mc_summary.json for a runs table (as numbers: read_runs_csv_numbers with summary_column; each
/// statistic reads one column at a time from its scratch file): "status" complete (every run of the range is in the
/// table) or partial (an interrupted campaign; --resume completes it); runs done and failed; collision probability per kind with
/// a 95% Clopper-Pearson interval (over the runs that did not fail numerically); the runs
/// needed to claim p <= 0.27% at 95% with zero collisions; per-pair clearance statistics;
/// separation velocity and tip-off statistics per payload; the worst runs by clearance with
/// their replay command (dir names the campaign directory in it); the close fly-bys apart
/// from the collisions; with req, the requirements (mc/requirement_stats.hpp).
std::string campaign_summary_json(const RunsNumbers& t, const CampaignInfo& info,
                                  const std::string& dir, const RequirementsSpec* req = nullptr);

/// Merges shard directories (same scenario digest, seed and header; disjoint runs) into
/// out_dir: campaign.json, runs.csv (in run order), mc_summary.json. Returns the rows merged.
/// Throws std::runtime_error on a mismatch or an overlap, DirLockedError when a shard is being
/// written (its lock is held) or out_dir is locked (unless caller_holds_lock).
std::int64_t merge_campaigns(const std::vector<std::string>& dirs, const std::string& out_dir,
                             bool caller_holds_lock = false);



}  // namespace mast
