#pragma once
// The `mast` commands. Each returns the process exit status.

#include <string>
#include <vector>

#include "scenario/diagnostics.hpp"
#include "scenario/scenario.hpp"

namespace mast::cli {

/// Exit statuses shared by every command.
enum Exit : int {
  kOk = 0,
  kCollision = 1,
  kInvalidInput = 2,
  kNumericalFailure = 3,
  /// a requirement failed (mast run / mast mc --fail-on-requirement)
  kRequirementFailed = 4,
  kUsage = 64
};

int cmd_check(const std::vector<std::string>& args);
int cmd_run(const std::vector<std::string>& args);
int cmd_report(const std::vector<std::string>& args);
int cmd_export(const std::vector<std::string>& args);
/// Writes DIR/trajectory.oem and/or DIR/attitude.aem from DIR/trajectory.csv (mast export,
/// mast run --ccsds); prints each path unless quiet. Throws std::runtime_error.
void write_ccsds(const std::string& dir, double epoch_julian_date_tt, const std::string& comment,
                 bool oem, bool aem, bool quiet);
/// Writes DIR/report.html with the default options (mast run --report); prints the path and
/// size unless quiet, or the error. Returns kOk or kInvalidInput.
int write_report_for(const std::string& dir, bool quiet);

/// Prints the assembled upper stage and the routing table of a valid scenario (mast check).
void print_assembly(const Scenario& sc);
void print_routing(const Scenario& sc);

/// A command-line number: the whole of s, finite and > 0.
bool parse_positive(const std::string& s, double& out);

/// Prints "SOURCE: message" lines for every load error to stderr.
void print_load_errors(const std::string& source, const std::vector<Diagnostic>& errors);

}  // namespace mast::cli
