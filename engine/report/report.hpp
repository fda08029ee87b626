#pragma once
// The visual report (docs/report.md): DIR/report.html, one self-contained page (three.js,
// Chart.js, the page's own script and the data inlined) for a run directory (summary.json,
// trajectory.csv, pairs.csv, geometry.json) or a Monte Carlo directory (runs.csv,
// mc_summary.json).

#include <cstddef>
#include <string>

#include "report/decimate.hpp"

namespace mast::report {

/// What a directory holds.
enum class DirKind { kRun, kCampaign, kUnknown };
/// kRun with summary.json and trajectory.csv, kCampaign with runs.csv and mc_summary.json.
DirKind detect_dir(const std::string& dir);

struct ReportOptions {
  /// Where Debian's libjs-three and libjs-chart.js install (three/three.min.js,
  /// chart.js/chart.min.js under it).
  std::string js_dir = "/usr/share/javascript";
  /// The page may not exceed this size; the trajectory tolerances are doubled until it fits
  /// (the must-keep samples are always kept), bytes.
  std::size_t max_bytes = 10'000'000;
  /// Interpolation tolerances of the bodies' poses on the page.
  PoseTolerance tolerance;
  /// geometry.json text to use when the run directory has none ("" = read DIR/geometry.json).
  std::string geometry_json;
};

/// What writing a report did.
struct ReportStats {
  std::string path;
  std::size_t bytes = 0;
  /// Pose samples in trajectory.csv (bodies x times) and on the page.
  std::size_t samples_in = 0, samples_out = 0;
  /// The position and angle tolerances used (after any doubling for the size budget).
  PoseTolerance tolerance_used;
};

/// The page data of a run directory (a JSON object, see docs/report.md). Throws
/// std::runtime_error naming the file that is missing or bad.
std::string run_page_data(const std::string& dir, const ReportOptions& opt, ReportStats* stats,
                          std::size_t data_budget_bytes);
/// The page data of a Monte Carlo directory.
std::string campaign_page_data(const std::string& dir);

/// The JavaScript libraries inlined in the page; throws std::runtime_error naming the missing
/// file and the Debian package that provides it.
struct JsLibraries {
  std::string three, chart;
};
JsLibraries read_js_libraries(const std::string& js_dir);

/// The page: the template with the libraries, the page script and the data inlined.
std::string report_html(const std::string& page_data_json, const JsLibraries& libs);

/// Writes DIR/report.html (through a temporary file) for a run or a campaign directory.
/// Throws std::runtime_error with a clear message on any failure.
ReportStats write_report(const std::string& dir, const ReportOptions& opt);

/// The embedded page template (engine/report/template/, generated at build time).
extern const char* const kTemplateHtml;
extern const char* const kTemplateCss;
extern const char* const kTemplateJs;

}  // namespace mast::report
