#include "report/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "mc/runs_table.hpp"
#include "output/run_outputs.hpp"
#include "report/io.hpp"

namespace mast::report {

namespace {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

// text inlined in a <script> element must not close it
std::string script_safe(std::string s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

void replace_once(std::string& text, const std::string& token, const std::string& with) {
  const std::size_t at = text.find(token);
  if (at == std::string::npos) throw std::runtime_error("report template: no " + token);
  text.replace(at, token.size(), with);
}

}  // namespace

DirKind detect_dir(const std::string& dir) {
  const fs::path d(dir);
  if (fs::exists(d / "summary.json") && fs::exists(d / "trajectory.csv")) return DirKind::kRun;
  if (fs::exists(d / "runs.csv") && fs::exists(d / "mc_summary.json")) return DirKind::kCampaign;
  return DirKind::kUnknown;
}

JsLibraries read_js_libraries(const std::string& js_dir) {
  const fs::path three = fs::path(js_dir) / "three" / "three.min.js";
  const fs::path chart = fs::path(js_dir) / "chart.js" / "chart.min.js";
  for (const auto& [path, pkg] : {std::pair{three, "libjs-three"}, std::pair{chart, "libjs-chart.js"}})
    if (!fs::exists(path))
      throw std::runtime_error(path.string() + " is missing: install the Debian package " + pkg +
                               " (`make deps`, or apt-get install " + pkg + ")");
  return {read_text(three), read_text(chart)};
}

namespace {

constexpr const char* kDataToken = "@@MAST_DATA@@";

// the page with everything but its data inlined (the data token still in)
std::string page_shell(const JsLibraries& libs) {
  std::string html = kTemplateHtml;
  replace_once(html, "@@MAST_CSS@@", kTemplateCss);
  replace_once(html, "@@MAST_THREE_JS@@", script_safe(libs.three));
  replace_once(html, "@@MAST_CHART_JS@@", script_safe(libs.chart));
  replace_once(html, "@@MAST_REPORT_JS@@", script_safe(kTemplateJs));
  return html;
}

// the data last: its text may hold anything, the other tokens are looked up before it is in
std::string fill_shell(std::string shell, const std::string& page_data_json) {
  replace_once(shell, kDataToken, script_safe(page_data_json));
  return shell;
}

}  // namespace

std::string report_html(const std::string& page_data_json, const JsLibraries& libs) {
  return fill_shell(page_shell(libs), page_data_json);
}

std::string campaign_page_data(const std::string& dir_str) {
  const fs::path dir(dir_str);
  const json summary =
      parse_json(read_text(dir / "mc_summary.json"), (dir / "mc_summary.json").string());
  // only the columns the page shows (a large campaign's runs.csv is not held whole)
  auto ends_with = [](const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
  };
  const RunsTable runs = read_runs_csv_columns((dir / "runs.csv").string(), [&](const std::string& n) {
    return ends_with(n, ".min_surface_m") || ends_with(n, ".sep_vel_mps") || ends_with(n, ".tip_off_dps");
  });
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < runs.header.size(); ++i)
      if (runs.header[i] == name) return static_cast<int>(i);
    return -1;
  };
  // a column as numbers (null where empty or not a number)
  auto values = [&](int c) {
    json v = json::array();
    for (const auto& row : runs.rows) {
      const std::string& f = row[static_cast<std::size_t>(c)];
      char* end = nullptr;
      const double x = std::strtod(f.c_str(), &end);
      if (f.empty() || end != f.c_str() + f.size() || !std::isfinite(x)) v.push_back(nullptr);
      else v.push_back(x);
    }
    return v;
  };
  json page;
  page["kind"] = "campaign";
  page["scenario"] = summary.value("scenario", "");
  page["summary"] = summary;
  const int c_run = column("run"), c_status = column("status");
  if (c_run < 0 || c_status < 0) throw std::runtime_error((dir / "runs.csv").string() + ": no run or status column");
  page["run"] = values(c_run);
  json status = json::array();
  for (const auto& row : runs.rows) status.push_back(row[static_cast<std::size_t>(c_status)]);
  page["status"] = status;
  // minimum clearance of the pairs with the smallest minima (mc_summary order is pair order)
  std::vector<std::pair<double, std::string>> closest;
  for (const json& p : summary.value("clearance", json::array())) {
    const json ms = p.value("min_surface_m", json::object());
    closest.emplace_back(ms.value("min", 1e300), p.value("pair", ""));
  }
  std::stable_sort(closest.begin(), closest.end());
  json clearance = json::array();
  for (const auto& [m, pair] : closest) {
    if (clearance.size() >= 12) break;
    const int c = column(pair + ".min_surface_m");
    if (c < 0) continue;
    clearance.push_back({{"pair", pair}, {"min_surface_m", values(c)}});
  }
  page["clearance"] = clearance;
  json seps = json::array();
  for (const json& s : summary.value("separations", json::array())) {
    const std::string p = s.value("payload", "");
    const int cv = column(p + ".sep_vel_mps"), ct = column(p + ".tip_off_dps");
    if (cv < 0 || ct < 0) continue;
    seps.push_back({{"payload", p}, {"sep_vel_mps", values(cv)}, {"tip_off_dps", values(ct)}});
  }
  page["separations"] = seps;
  page["dir"] = fs::absolute(dir).lexically_normal().string();
  return page.dump();
}

ReportStats write_report(const std::string& dir, const ReportOptions& opt) {
  ReportStats stats;
  const DirKind kind = detect_dir(dir);
  if (kind == DirKind::kUnknown)
    throw std::runtime_error(dir + " is neither a run directory (summary.json, trajectory.csv) "
                             "nor a Monte Carlo directory (runs.csv, mc_summary.json)");
  const std::string shell = page_shell(read_js_libraries(opt.js_dir));
  std::string data;
  if (kind == DirKind::kRun) {
    // the page without data sets the budget of the data
    const std::size_t fixed = shell.size() - std::string(kDataToken).size();
    const std::size_t budget = opt.max_bytes > fixed ? opt.max_bytes - fixed : 0;
    data = run_page_data(dir, opt, &stats, budget);
  } else {
    data = campaign_page_data(dir);
  }
  const std::string html = fill_shell(shell, data);
  stats.path = (fs::path(dir) / "report.html").string();
  stats.bytes = html.size();
  write_file_atomically(stats.path, html);
  return stats;
}

}  // namespace mast::report
