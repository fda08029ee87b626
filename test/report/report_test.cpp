// The visual report of a run (engine/report/report.hpp): the page is one file with the data
// inlined; the decimated tracks reproduce trajectory.csv within the tolerance; the close
// approaches and the collision survive the decimation; the size bound holds. The JavaScript
// libraries are stand-ins here (the browser test, make test-browser, uses Debian's).

#include "report/report.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "output/run_outputs.hpp"
#include "report/csv_reader.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mast;
using json = nlohmann::json;

// runs a scenario with the outputs of `mast run` into dir
void run_to(const std::string& scenario_file, const fs::path& dir) {
  LoadResult r = load_scenario_file(std::string(MAST_SOURCE_DIR) + "/scenarios/" + scenario_file);
  REQUIRE(r.ok());
  RunStreams streams(dir.string());
  Simulation sim(r.scenario);
  streams.attach(sim);
  sim.run_to_end();
  streams.close();
  RunInfo info;
  if (sim.stopped_by_collision()) info.status = RunStatus::kCollision;
  write_run_files(dir.string(), sim, info);
}

// stand-ins for three.min.js and chart.min.js (with a closing script tag to be escaped)
fs::path fake_js_dir(const fs::path& root) {
  fs::create_directories(root / "three");
  fs::create_directories(root / "chart.js");
  mast::test::write_text(root / "three" / "three.min.js", "var THREE={};/* </script> */");
  mast::test::write_text(root / "chart.js" / "chart.min.js", "var Chart=function(){};");
  return root;
}

// the page data back from report.html
json page_data(const std::string& html) {
  const std::string open = "<script id=\"mast-data\" type=\"application/json\">";
  const auto a = html.find(open);
  REQUIRE(a != std::string::npos);
  const auto b = html.find("</script>", a + open.size());
  REQUIRE(b != std::string::npos);
  std::string text = html.substr(a + open.size(), b - a - open.size());
  return json::parse(text);  // "<\/" is a valid JSON escape of "</"
}

Quat quat_at(const json& q, std::size_t k) {
  return Quat(q[4 * k].get<double>(), q[4 * k + 1].get<double>(), q[4 * k + 2].get<double>(),
              q[4 * k + 3].get<double>()).normalized();
}

// the page's interpolation of a track (report.js interpTrack), written again here
void interp(const json& tr, double t, Vec3& p, Quat& q) {
  const json& ts = tr["t"];
  const std::size_t n = ts.size();
  std::size_t lo = 0, hi = 0;
  if (t <= ts[0].get<double>()) lo = hi = 0;
  else if (t >= ts[n - 1].get<double>()) lo = hi = n - 1;
  else {
    hi = 1;
    while (ts[hi].get<double>() < t) ++hi;
    lo = hi - 1;
  }
  const double t0 = ts[lo].get<double>(), t1 = ts[hi].get<double>();
  const double u = hi == lo ? 0.0 : (t - t0) / (t1 - t0);
  const json& P = tr["p"];
  for (int i = 0; i < 3; ++i)
    p[i] = P[3 * lo + i].get<double>() + u * (P[3 * hi + i].get<double>() - P[3 * lo + i].get<double>());
  q = quat_at(tr["q"], lo).slerp(u, quat_at(tr["q"], hi));
}

struct Csv {
  std::vector<double> t;
  std::map<std::string, std::vector<Vec3>> pos;
  std::map<std::string, std::vector<Quat>> quat;
};
Csv read_traj(const fs::path& p) {
  const report::CsvTable c = report::read_csv(p.string());
  Csv out;
  for (const auto& row : c.rows) {
    const double t = std::stod(row[0]);
    if (out.t.empty() || out.t.back() != t) out.t.push_back(t);
    out.pos[row[1]].emplace_back(std::stod(row[2]), std::stod(row[3]), std::stod(row[4]));
    out.quat[row[1]].push_back(Quat(std::stod(row[8]), std::stod(row[9]), std::stod(row[10]), std::stod(row[11])));
  }
  return out;
}

}  // namespace

TEST_CASE("report of the collision case: one file, the collision kept, tracks within tolerance") {
  const fs::path dir = mast::test::fresh_dir("report/collision_case");
  run_to("collision_case.json", dir);
  report::ReportOptions opt;
  opt.js_dir = fake_js_dir(dir / "js").string();
  const report::ReportStats st = report::write_report(dir.string(), opt);
  CHECK(st.path == (dir / "report.html").string());
  const std::string html = mast::test::read_text(dir / "report.html");
  CHECK(html.size() == st.bytes);
  CHECK(st.bytes < opt.max_bytes);
  // self-contained: the libraries inline, their closing tags escaped, nothing fetched
  CHECK(html.find("var THREE={};/* <\\/script> */") != std::string::npos);
  CHECK(html.find("<script src") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("@@MAST_") == std::string::npos);

  const json d = page_data(html);
  CHECK(d["kind"] == "run");
  CHECK(d["status"] == "collision");
  REQUIRE(d["bodies"].size() == 21);
  CHECK(d["bodies"][0]["shapes"].size() > 3);
  // the colliding pair is the first pair of interest; its last sample is the contact
  const json& p = d["pairs"][0];
  CHECK(d["bodies"][p["a"].get<int>()]["name"] == "mini_sat");
  CHECK(d["bodies"][p["b"].get<int>()]["name"] == "micro_0");
  const json summary = json::parse(mast::test::read_text(dir / "summary.json"));
  double min_surface = 1e9, t_min = 0;
  for (std::size_t k = 0; k < p["surf"].size(); ++k)
    if (p["surf"][k].get<double>() < min_surface) min_surface = p["surf"][k], t_min = p["t"][k];
  for (const json& s : summary["pairs"])
    if (s["body_a"] == "mini_sat" && s["body_b"] == "micro_0") {
      CHECK(min_surface == doctest::Approx(s["min_surface_distance_m"].get<double>()).epsilon(1e-4));
      CHECK(t_min == doctest::Approx(s["t_min_surface_distance_s"].get<double>()));
      CHECK(s["flags"].size() >= 2);
    }
  CHECK((p["flags"].back().get<int>() & 1) == 1);
  // the verdict's closest approaches: the colliding pair, and a payload next to the stage
  CHECK(d["closest"]["payloads"]["body_a"] == "mini_sat");
  CHECK(d["closest"]["payloads"]["body_b"] == "micro_0");
  CHECK(d["closest"]["stage"]["body_a"] == "upper_stage");
  CHECK(d["closest"]["stage"]["min_surface_distance_m"].get<double>() > d["closest"]["payloads"]["min_surface_distance_m"].get<double>());
  // the collision's time is a sample of both bodies' free tracks
  const double t_end = d["t_end_s"];
  for (int b : {p["a"].get<int>(), p["b"].get<int>()}) {
    const json& ts = d["tracks"][b]["free"]["t"];
    CHECK(ts.back().get<double>() == doctest::Approx(t_end));
  }

  // every sample of trajectory.csv is reproduced by the page's interpolation within the
  // tolerance (plus the 1e-4 m / 1e-6 rounding of the numbers on the page)
  const Csv csv = read_traj(dir / "trajectory.csv");
  const double tol_m = d["decimation"]["pos_tol_m"].get<double>() + 2e-4;
  const double tol_rad = d["decimation"]["angle_tol_deg"].get<double>() * kDegToRad + 1e-5;
  double worst_m = 0, worst_rad = 0;
  std::size_t checked = 0;
  for (std::size_t b = 1; b < d["bodies"].size(); ++b) {
    const std::string name = d["bodies"][b]["name"];
    const json& tr = d["tracks"][b];
    const double t_switch = tr["t_switch_s"].is_null() ? 1e300 : tr["t_switch_s"].get<double>();
    for (std::size_t k = 0; k < csv.t.size(); ++k) {
      const double t = csv.t[k];
      const Quat qus = csv.quat.at("upper_stage")[k].normalized();
      const Vec3 rel = csv.pos.at(name)[k] - csv.pos.at("upper_stage")[k];
      Vec3 p_page;
      Quat q_page;
      Vec3 p_true;
      Quat q_true;
      if (!tr["attached"].is_null() && (tr["free"].is_null() || t <= t_switch)) {
        interp(tr["attached"], t, p_page, q_page);
        p_true = qus.conjugate() * rel;
        q_true = qus.conjugate() * csv.quat.at(name)[k].normalized();
      } else {
        interp(tr["free"], t, p_page, q_page);
        p_true = rel;
        q_true = csv.quat.at(name)[k].normalized();
      }
      worst_m = std::max(worst_m, (p_page - p_true).norm());
      worst_rad = std::max(worst_rad, report::angle_between(q_page, q_true));
      ++checked;
    }
  }
  CHECK(checked == 20 * csv.t.size());
  CHECK(worst_m <= tol_m);
  CHECK(worst_rad <= tol_rad);
  // and most samples were dropped
  CHECK(d["decimation"]["samples_out"].get<double>() < 0.2 * d["decimation"]["samples_in"].get<double>());
}

TEST_CASE("the size budget coarsens the tolerance and keeps the close approaches") {
  const fs::path dir = mast::test::fresh_dir("report/vega_budget");
  run_to("vega_ssms.json", dir);
  report::ReportOptions opt;
  opt.js_dir = fake_js_dir(dir / "js").string();
  const report::ReportStats full = report::write_report(dir.string(), opt);
  CHECK(full.tolerance_used.pos_m == opt.tolerance.pos_m);
  // a budget of 60% of the page forces coarser tolerances
  opt.max_bytes = full.bytes * 6 / 10;
  const report::ReportStats small = report::write_report(dir.string(), opt);
  CHECK(small.bytes <= opt.max_bytes);
  CHECK(small.tolerance_used.pos_m > opt.tolerance.pos_m);
  CHECK(small.samples_out < full.samples_out);
  // every pair's minimum-distance time is still bracketed by samples of both bodies' tracks
  const json d = page_data(mast::test::read_text(dir / "report.html"));
  std::map<std::string, int> index;
  for (std::size_t b = 0; b < d["bodies"].size(); ++b) index[d["bodies"][b]["name"]] = static_cast<int>(b);
  const json summary = json::parse(mast::test::read_text(dir / "summary.json"));
  const Csv csv = read_traj(dir / "trajectory.csv");
  int pairs_checked = 0;
  for (const json& s : summary["pairs"]) {
    const double t = s["t_min_surface_distance_s"];
    // the trajectory samples around t
    const auto hi = std::lower_bound(csv.t.begin(), csv.t.end(), t);
    const double after = hi == csv.t.end() ? csv.t.back() : *hi;
    const double before = (hi != csv.t.end() && *hi == t) || hi == csv.t.begin() ? after : *(hi - 1);
    for (const char* who : {"body_a", "body_b"}) {
      const int b = index[s[who].get<std::string>()];
      if (b == 0) continue;
      const json& tr = d["tracks"][b];
      bool found_before = false, found_after = false;
      for (const char* part : {"attached", "free"}) {
        if (tr[part].is_null()) continue;
        for (const json& x : tr[part]["t"]) {
          found_before = found_before || x.get<double>() == before;
          found_after = found_after || x.get<double>() == after;
        }
      }
      CAPTURE(s["body_a"]);
      CAPTURE(s["body_b"]);
      CHECK(found_before);
      CHECK(found_after);
    }
    ++pairs_checked;
  }
  CHECK(pairs_checked == 210);
}

TEST_CASE("missing inputs are clear errors") {
  const fs::path dir = mast::test::fresh_dir("report/missing");
  report::ReportOptions opt;
  opt.js_dir = (dir / "nojs").string();
  CHECK(report::detect_dir(dir.string()) == report::DirKind::kUnknown);
  CHECK_THROWS_WITH(report::write_report(dir.string(), opt),
                    doctest::Contains("neither a run directory"));
  mast::test::write_text(dir / "summary.json", "{}");
  mast::test::write_text(dir / "trajectory.csv", "t_s,body\n");
  CHECK(report::detect_dir(dir.string()) == report::DirKind::kRun);
  CHECK_THROWS_WITH(report::write_report(dir.string(), opt), doctest::Contains("libjs-three"));
  opt.js_dir = fake_js_dir(dir / "js").string();
  CHECK_THROWS_WITH(report::write_report(dir.string(), opt), doctest::Contains("geometry.json is missing"));
  CHECK(!fs::exists(dir / "report.html"));
}

TEST_CASE("a trajectory cut in the middle of a sample (a failed run) loses only that sample") {
  const fs::path dir = mast::test::fresh_dir("report/cut");
  run_to("collision_case.json", dir);
  // drop the last row: the final sample misses one body
  std::string traj = mast::test::read_text(dir / "trajectory.csv");
  traj.pop_back();
  traj.erase(traj.rfind('\n') + 1);
  mast::test::write_text(dir / "trajectory.csv", traj);
  report::ReportOptions opt;
  opt.js_dir = fake_js_dir(dir / "js").string();
  report::write_report(dir.string(), opt);
  const json d = page_data(mast::test::read_text(dir / "report.html"));
  const Csv csv = read_traj(dir / "trajectory.csv");
  CHECK(d["t_end_s"].get<double>() == doctest::Approx(csv.t[csv.t.size() - 2]));
  // a body missing in the middle is an error naming the body and the time
  traj.insert(traj.find('\n') + 1, "0,upper_stage,7178137.931381,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0\n");
  const std::size_t second = traj.find("\n1,");
  REQUIRE(second != std::string::npos);
  mast::test::write_text(dir / "trajectory.csv", traj);
  CHECK_NOTHROW(report::write_report(dir.string(), opt));  // a repeated row overwrites
  std::string gap = mast::test::read_text(dir / "trajectory.csv");
  const std::size_t row = gap.find("\n1,mini_sat,");
  REQUIRE(row != std::string::npos);
  gap.erase(row + 1, gap.find('\n', row + 1) - row);
  mast::test::write_text(dir / "trajectory.csv", gap);
  CHECK_THROWS_WITH(report::write_report(dir.string(), opt),
                    doctest::Contains("body mini_sat has no row at t = 1"));
}
