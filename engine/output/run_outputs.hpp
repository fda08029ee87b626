#pragma once
// Run outputs: trajectory.csv and pairs.csv (streamed while the run goes into NAME.part,
// renamed to NAME when closed), events.csv and summary.json (written atomically: a temporary
// file, then a rename). A crash leaves at most a .part file, never a truncated NAME.

#include <cstdio>
#include <string>
#include <vector>

#include "output/csv_line.hpp"
#include "sim/simulation.hpp"

namespace mast {

/// Streams one row per body at every sample: t_s, body, ECI position and velocity of the CoG,
/// quaternion body->ECI (w, x, y, z), body rates (deg/s).
class TrajectoryCsvWriter {
 public:
  /// Opens path.part for writing; throws std::runtime_error if it cannot.
  explicit TrajectoryCsvWriter(const std::string& path);
  ~TrajectoryCsvWriter();
  TrajectoryCsvWriter(const TrajectoryCsvWriter&) = delete;
  TrajectoryCsvWriter& operator=(const TrajectoryCsvWriter&) = delete;
  /// Writes the rows of one sample; throws std::runtime_error when a write failed (disk full,
  /// file size limit).
  void sample(const Simulation& sim);
  /// Flushes, closes and renames path.part to path (also done by the destructor); throws
  /// std::runtime_error when the file could not be written.
  void close();
  /// Closes path.part and leaves it so named (a run that could not finish: out of memory).
  void abandon();
  std::int64_t rows() const { return rows_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  std::int64_t rows_ = 0;
  CsvLine line_;
};

/// Streams, at every sample, one row per monitored pair whose CoG distance is below the
/// scenario's report distance: t_s, body_a, body_b, cog_distance_m, surface_distance_m,
/// surface_exact, range_rate_mps, flags (CollisionFlag bits; see summary.json).
class PairsCsvWriter {
 public:
  explicit PairsCsvWriter(const std::string& path);
  ~PairsCsvWriter();
  PairsCsvWriter(const PairsCsvWriter&) = delete;
  PairsCsvWriter& operator=(const PairsCsvWriter&) = delete;
  /// As TrajectoryCsvWriter::sample.
  void sample(const Simulation& sim);
  /// As TrajectoryCsvWriter::close.
  void close();
  /// As TrajectoryCsvWriter::abandon.
  void abandon();

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  CsvLine line_;
};

/// How a run ended.
/// completed: to the end time; collision: stopped by a geometric collision; numerical_failure.
enum class RunStatus { kCompleted, kCollision, kNumericalFailure };
const char* run_status_name(RunStatus s);

/// What summary.json holds besides the simulation's own state.
struct RunInfo {
  RunStatus status = RunStatus::kCompleted;
  /// The failure message, for a numerical failure.
  std::string message;
  double wall_time_s = 0.0;
};

/// Writes text to path through a temporary file (path.tmp.PID, fsync'ed) and a rename; throws
/// std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& text);

/// events.csv: t_s, event, body, other, detail (the bodies' names from the scenario, the
/// detail formatted from the event's numbers).
std::string events_csv(const Scenario& sc, const std::vector<Event>& events);
/// separations.csv: per payload, times, separation velocity (ECI and attachment frame),
/// tip-off rates and attachment drift.
std::string separations_csv(const Simulation& sim);
/// joint_loads.csv: t_s, payload, joint_active, force and torque (payload body axes; torque
/// about the interface point), one row per ODE step while a payload is in ODE.
std::string joint_loads_csv(const Simulation& sim);
/// actuator_forces.csv: t_s, payload, actuator (index in the payload's separation/actuators),
/// force_n (along its push direction, on the payload, over the ODE step's kick window),
/// impulse_ns (delivered so far), one row per actuator per ODE step of its actuation.
std::string actuator_forces_csv(const Simulation& sim);
/// summary.json: scenario, status, times, steps, per body the final ECI state and osculating
/// elements, separations, events.
std::string summary_json(const Simulation& sim, const RunInfo& info);

/// A run's streamed outputs in dir: trajectory.csv and pairs.csv, written at each of the
/// simulation's samples once attach() has set its sampler (the streams must outlive the run).
struct RunStreams {
  explicit RunStreams(const std::string& dir);
  void attach(Simulation& sim);
  /// As TrajectoryCsvWriter::close, for both.
  void close();
  /// As TrajectoryCsvWriter::abandon, for both.
  void abandon();
  TrajectoryCsvWriter trajectory;
  PairsCsvWriter pairs;
};

/// A run's other outputs in dir, each written atomically: events.csv, separations.csv,
/// joint_loads.csv, actuator_forces.csv, pair_samples.csv (output/pair_samples_csv.hpp),
/// summary.json and geometry.json.
void write_run_files(const std::string& dir, const Simulation& sim, const RunInfo& info);

/// summary.json of a run that failed before its first step (its state at t = 0 already
/// broke a limit, so no Simulation exists): scenario, status and message, t_end_s, zero
/// simulated time and steps, and empty bodies, separations, pairs, requirements and events.
std::string summary_json_before_start(const Scenario& sc, const RunInfo& info);
/// Writes summary.json (summary_json_before_start) and an events.csv with its header only.
void write_failed_run_files(const std::string& dir, const Scenario& sc, const RunInfo& info);

}  // namespace mast
