#pragma once
// The progress of `mast mc` on a terminal: a bar, runs/s, elapsed time, ETA, collisions and
// requirement failures so far, the worst clearance so far; and the "resuming from K of N"
// line. Nothing is drawn when the stream is not a terminal.

#include <cstdint>
#include <cstdio>
#include <ios>
#include <string>
#include <vector>

#include "mc/campaign.hpp"
#include "scenario/scenario.hpp"

namespace mast::cli {

/// What the progress line shows.
struct ProgressState {
  std::int64_t done = 0, total = 0, ran_now = 0;
  std::int64_t collisions = 0, failures = 0;
  /// Runs in runs.csv so far (kept from before a resume included) that broke a scenario
  /// requirement.
  std::int64_t requirement_failures = 0;
  /// The smallest minimum surface distance of any pair in runs.csv so far, m (inf: none yet),
  /// and its run.
  double worst_clearance_m = 0.0;
  std::int64_t worst_run = -1;
  double elapsed_s = 0.0;
};

/// One line of at most width columns: "[#####.....] 28/200 14% 0.85 runs/s elapsed 33s
/// ETA 3m22s collisions 0 req. failures 3 failed 0 worst clearance 0.412 m (run 17)"; the bar
/// takes what the text leaves (at least 10 columns); on a narrow terminal the words are
/// shortened ("28/200 0.9/s 33s ETA 3m22s coll 0 req 3 fail 0 worst 0.412 m@17", a bar of
/// at least 4 columns), then cut.
std::string format_progress_line(const ProgressState& s, int width);

/// "5s", "3m22s", "1h05m"; "?" when unknown (negative or huge).
std::string format_duration(double s);

/// A runs.csv row checked against the scenario's requirements, with the header's column
/// names: the smallest pair clearance (*.min_surface_m, inf when none) and whether a
/// requirement failed (min_clearance_m against the clearances, min_separation_velocity_mps
/// against *.sep_vel_mps, max_tip_off_rate_dps against *.tip_off_dps).
struct RowVerdict {
  double min_clearance_m;
  bool requirement_failed = false;
};
RowVerdict check_row(const std::vector<std::string>& header, const std::vector<std::string>& row,
                     const RequirementsSpec& req);

/// The progress of a campaign on out while it runs, when enabled (not --quiet): the resume
/// line at the first row, then, only on a terminal, the bar (redrawn at most 10 times
/// a second, and at the last run).
class ProgressBar {
 public:
  /// terminal: out reaches a terminal (isatty, or an MPI job's forwarded stderr).
  ProgressBar(const Scenario& sc, const std::string& runs_csv_path, std::FILE* out, bool enabled,
              bool terminal);
  /// True when the bar is drawn (enabled and on a terminal).
  bool active() const { return active_; }
  /// After each row written (CampaignOptions::progress).
  void update(const CampaignProgress& p);
  /// Ends the line (call once the campaign returns).
  void finish();

 private:
  RequirementsSpec req_;
  std::string runs_path_;
  std::FILE* out_;
  bool enabled_, active_;
  bool drawn_ = false, started_ = false;
  std::streamoff offset_ = 0;
  std::vector<std::string> header_;
  ProgressState state_;
  double t0_s_, last_draw_s_ = -1.0;
};

/// "resuming from K of N runs" (K rows kept from an interrupted campaign), or "" when nothing
/// was kept.
std::string resume_line(std::int64_t kept, std::int64_t total);

}  // namespace mast::cli
