#pragma once
// runs.csv: one row per run of a campaign. The columns are fixed by the scenario (its
// dispersions, bodies and pairs), so every shard of a campaign writes the same header. Numbers
// are written with 17 significant digits, so a row read back is the run's exact values.
//
// Columns: run, seed, status (ok | collision | numerical_failure), message, t_end_s (time
// reached), inertia_rejections, other_rejections, every drawn value (mc/dispersion.hpp names),
// any_geometry, any_constant_spheres, any_growing_spheres, any_flyby (0/1 over the pairs), per
// pair A/B: .min_surface_m, .t_min_surface_s, .flags (CollisionFlag bits; empty when the pair
// was never monitored), per attached payload P: P.sep_vel_mps (|relative velocity| to the
// upper stage at separation), P.tip_off_dps (|rate relative to the upper stage|, deg/s).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mc/dispersion.hpp"
#include "sim/simulation.hpp"

namespace mast {

/// The columns of a scenario's runs.csv.
struct RunsLayout {
  std::vector<std::string> draw_names;
  std::vector<std::string> body_names;
  /// Monitored pairs (body indices), in the clearance monitor's order.
  std::vector<std::pair<int, int>> pairs;
  /// Attached payloads (body indices), in scenario order.
  std::vector<int> separating;
};
/// The layout of a (valid) scenario; assembles one nominal Simulation to learn its pairs.
RunsLayout runs_layout(const Scenario& sc);
/// The header line (no newline).
std::string runs_csv_header(const RunsLayout& l);

/// How a campaign run ended.
// one byte: a large campaign's summary holds one per run (mc/runs_numbers.hpp)
enum class McStatus : std::uint8_t { kOk, kCollision, kNumericalFailure };
const char* mc_status_name(McStatus s);

/// One run's row and what the progress report needs.
struct RunRow {
  std::int64_t run = 0;
  McStatus status = McStatus::kOk;
  /// CollisionFlag bits raised by any pair.
  unsigned flags = 0;
  /// The line (no newline).
  std::string line;
};
/// The row of a run: sim is the run's simulation (nullptr when the draws failed before one was
/// built); message explains a failure.
RunRow runs_csv_row(const RunsLayout& l, std::int64_t run, const DrawRecord& draws,
                    const Simulation* sim, McStatus status, const std::string& message);

/// Simulates a campaign's runs one after another with one Simulation, so one ODE world and
/// its buffers, reused across runs (one per worker). A run's row depends only on (nominal
/// scenario, campaign seed, run), never on the runs simulated before it.
class RunSimulator {
 public:
  explicit RunSimulator(const RunsLayout& l) : layout_(l) {}
  /// Draws run `run` of the campaign and simulates it without outputs (joint loads off): a
  /// numerical failure, an ODE error or a draw that breaks its rules is recorded as
  /// numerical_failure with its message.
  RunRow run(const Scenario& nominal, std::uint64_t campaign_seed, std::int64_t run);

 private:
  const RunsLayout& layout_;
  std::unique_ptr<Simulation> sim_;
};


/// A runs.csv read back: header and complete rows (fields split on commas).
struct RunsTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// The rows' text, with their newlines (to write them back unchanged).
  std::vector<std::string> lines;
  /// Bytes of the file that hold the header and the complete rows.
  std::uint64_t complete_bytes = 0;
};
/// Reads runs.csv, keeping the header and the rows that end in a newline and have the header's
/// number of fields (a truncated last line is dropped). Throws std::runtime_error if the file
/// cannot be read or has no header.
RunsTable read_runs_csv(const std::string& path);
/// The same, streamed, keeping only the columns run, seed, status and those for which
/// keep(name) is true (header and rows hold those only; lines stays empty): what a summary of
/// a large campaign needs without holding its whole text (bench: 1000 vega_ssms rows are
/// ~19 MB of text and ~70 MB as fields).
RunsTable read_runs_csv_columns(const std::string& path,
                                const std::function<bool(const std::string&)>& keep);
/// Splits a line on commas.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace mast
