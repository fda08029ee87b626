// What an adversarial user tries on the command line, its files and its resources (issue 19):
// names that would forge error lines, a replay of a run outside the campaign, a run that fails
// at t = 0, file size and memory limits, a full disk during a campaign, a truncation that
// would resample for ever. Every command must end with a message and an exit status, never a
// signal; the catalogue (bad_input_catalogue_test.cpp) holds the loader's refusals.

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "mc/dispersion.hpp"
#include "mc/mc_scenarios.hpp"
#include "scenario/load_scenario.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using mast::test::fresh_dir;
using mast::test::read_text;
using mast::test::run_mast;
using mast::test::sh_quote;
using mast::test::write_text;
using Cli = mast::test::CliResult;

json demo() {
  return json::parse(read_text(fs::path(MAST_SOURCE_DIR) / "scenarios" / "separation_demo.json"));
}

// `sh -c "LIMITS; exec mast ARGS"`: the exit status (-1 when a signal ended it) and the output
struct ShellResult {
  int status = -1;
  int signal = 0;
  std::string err;
};
ShellResult run_limited(const std::string& limits, const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string inner = limits + "; exec " + sh_quote(MAST_CLI_PATH) + " " + args;
  const std::string cmd = "sh -c " + sh_quote(inner) + " </dev/null >/dev/null 2>" +
                          sh_quote(err.string());
  const int rc = std::system(cmd.c_str());
  ShellResult r;
  // sh reports a child ended by signal N as exit status 128 + N
  if (rc != -1 && WIFEXITED(rc)) {
    r.status = WEXITSTATUS(rc);
    if (r.status > 128) r.signal = r.status - 128;
  }
  r.err = read_text(err);
  return r;
}

bool has_line_starting(const std::string& text, const std::string& head) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(head, 0) == 0) return true;
  return false;
}

bool has_control_bytes(const std::string& text) {
  for (char c : text)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f) return true;
  return false;
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.find(".part") != std::string::npos || f.find(".tmp") != std::string::npos)
      v.push_back(f);
  }
  return v;
}

}  // namespace

TEST_CASE("CLI: names from the file or the command line reach stderr with control characters escaped") {
  const fs::path dir = fresh_dir("robustness/hostile/escape");
  json j = demo();
  j["payloads"][0]["name"] = "evil\nfake.json: /x: injected";
  j["payloads"][1]["name"] = "red\x1b[31mtext";
  j["upper_stage"]["bad\x1b]0;title\x07key"] = 1;  // an unknown key
  const fs::path file = dir / "evil.json";
  write_text(file, j.dump(2));
  const Cli check = run_mast("check " + sh_quote(file.string()), dir);
  CHECK(check.status == 2);
  // the name is quoted with a visible \n, and no line of stderr was forged
  CHECK_MESSAGE(check.err.find("(got \"evil\\nfake.json: /x: injected\"") != std::string::npos,
                check.err);
  CHECK_FALSE(has_line_starting(check.err, "fake.json"));
  CHECK(check.err.find("red\\e[31mtext") != std::string::npos);
  CHECK(check.err.find("/upper_stage/bad\\e]0;title\\x07key: unknown key") != std::string::npos);
  CHECK_FALSE(has_control_bytes(check.err));

  // a file name with a newline and an escape code, given on the command line
  const std::string evil_path = (dir / "no\nsuch\x1b[2J.json").string();
  const Cli run = run_mast("run " + sh_quote(evil_path) + " --out " + sh_quote((dir / "o").string()), dir);
  CHECK(run.status == 2);
  CHECK(run.err.find("no\\nsuch\\e[2J.json: no such file") != std::string::npos);
  CHECK_FALSE(has_control_bytes(run.err));
  const Cli arg = run_mast("run " + sh_quote(file.string()) + " " + sh_quote("--x\nforged"), dir);
  CHECK(arg.status == 64);
  CHECK(arg.err.find("unexpected argument '--x\\nforged'") != std::string::npos);
  CHECK_FALSE(has_line_starting(arg.err, "forged"));
}

TEST_CASE("CLI: runs.csv column names are unique for every name the loader accepts") {
  // names that were distinct but collided once cleaned ("a,b"/"a;b", "x/y" + "upper_stage/x")
  // are refused (catalogue); the accepted alphabet keeps every column distinct
  const fs::path dir = fresh_dir("robustness/hostile/columns");
  json j = json::parse(mast::test::small_campaign_scenario_json(
      R"([{"target": "*", "parameter": "mass_kg", "sigma": 0.01, "relative": true}])", 30.0));
  j["upper_stage"]["name"] = "a-b";
  j["payloads"][0]["name"] = "a_b";
  j["payloads"][1]["name"] = "A-b_";
  write_text(dir / "names.json", j.dump(2));
  const Cli mc = run_mast("mc " + sh_quote((dir / "names.json").string()) +
                              " --runs 1 --threads 1 --quiet --out " + sh_quote((dir / "mc").string()),
                          dir);
  REQUIRE_MESSAGE(mc.status == 0, mc.err);
  const std::string runs = read_text(dir / "mc" / "runs.csv");
  std::istringstream header(runs.substr(0, runs.find('\n')));
  std::set<std::string> seen;
  std::string col;
  int n = 0;
  while (std::getline(header, col, ',')) {
    ++n;
    CHECK_MESSAGE(seen.insert(col).second, "duplicate column " << col);
  }
  CHECK(n > 10);
  CHECK(seen.count("a-b/a_b.min_surface_m") == 1);
  CHECK(seen.count("a_b/A-b_.min_surface_m") == 1);
}

TEST_CASE("CLI: mast replay refuses a run outside the campaign or the shard") {
  const fs::path dir = fresh_dir("robustness/hostile/replay");
  write_text(dir / "s.json", mast::test::small_campaign_scenario_json(
                                 R"([{"target": "*", "parameter": "t_sep_s", "sigma": 0.5}])", 30.0));
  const std::string sc = sh_quote((dir / "s.json").string());
  REQUIRE(run_mast("mc " + sc + " --runs 6 --threads 1 --quiet --out " +
                       sh_quote((dir / "full").string()), dir).status == 0);
  REQUIRE(run_mast("mc " + sc + " --runs 6 --runs-range 3:5 --threads 1 --quiet --out " +
                       sh_quote((dir / "shard").string()), dir).status == 0);
  auto replay = [&](const std::string& campaign, int run) {
    return run_mast("replay " + sh_quote((dir / campaign).string()) + " --run " +
                        std::to_string(run) + " --quiet --out " +
                        sh_quote((dir / ("r_" + campaign + std::to_string(run))).string()),
                    dir);
  };
  const Cli past_end = replay("full", 6);
  CHECK(past_end.status == 2);
  CHECK(past_end.err.find("run 6 is not in the campaign") != std::string::npos);
  CHECK(past_end.err.find("its runs are 0..5") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "r_full6" / "summary.json"));
  const Cli before_shard = replay("shard", 1);
  CHECK(before_shard.status == 2);
  CHECK(before_shard.err.find("its runs are 3..4") != std::string::npos);
  CHECK(replay("shard", 5).status == 2);
  // the last run of each is replayed, equal to its row
  CHECK(replay("full", 5).status == 0);
  const Cli in_shard = replay("shard", 4);
  REQUIRE_MESSAGE(in_shard.status == 0, in_shard.err);
  const std::string row = read_text(dir / "r_shard4" / "run.csv");
  CHECK(read_text(dir / "shard" / "runs.csv").find(row.substr(row.find('\n') + 1)) !=
        std::string::npos);
}

TEST_CASE("CLI: a run that fails at t = 0 still writes summary.json") {
  const fs::path dir = fresh_dir("robustness/hostile/fail_at_zero");
  json j = demo();
  j["upper_stage"]["initial"]["rate_body_dps"] = {1e6, 0, 0};
  write_text(dir / "spin.json", j.dump(2));
  const Cli run = run_mast("run " + sh_quote((dir / "spin.json").string()) + " --quiet --out " +
                               sh_quote((dir / "out").string()),
                           dir);
  CHECK(run.status == 3);
  CHECK(run.err.find("numerical failure") != std::string::npos);
  CHECK(run.err.find("upper_stage") != std::string::npos);
  REQUIRE(fs::exists(dir / "out" / "summary.json"));
  const json s = json::parse(read_text(dir / "out" / "summary.json"));
  CHECK(s["status"] == "numerical_failure");
  CHECK(s["message"].get<std::string>().find("upper_stage") != std::string::npos);
  CHECK(s["simulated_time_s"] == 0.0);
  CHECK(s["steps"] == 0);
  CHECK(fs::exists(dir / "out" / "events.csv"));
  CHECK(leftovers(dir / "out").empty());
}

TEST_CASE("files: a file size limit (ulimit -f) ends mast run with a message, not SIGXFSZ") {
  const fs::path dir = fresh_dir("robustness/hostile/fsize");
  const std::string sc = (fs::path(MAST_SOURCE_DIR) / "scenarios" / "separation_demo.json").string();
  // sh's ulimit -f counts 512-byte blocks: 32 KiB, less than the trajectory (~1 MB)
  const ShellResult r = run_limited("ulimit -f 64", "run " + sh_quote(sc) + " --quiet --out " +
                                                        sh_quote((dir / "out").string()),
                                    dir);
  CHECK_MESSAGE(r.signal == 0, "ended by signal " << r.signal << ": " << r.err);
  CHECK(r.status == 2);
  CHECK_MESSAGE(r.err.find("File too large") != std::string::npos, r.err);
  // the streamed outputs stay NAME.part, and the message says so
  CHECK(r.err.find("holds unfinished outputs (") != std::string::npos);
  CHECK(r.err.find("trajectory.csv.part") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out" / "summary.json"));
  CHECK_FALSE(fs::exists(dir / "out" / "trajectory.csv"));
  CHECK_FALSE(fs::exists(dir / "out" / "pairs.csv"));
}

#if !defined(__SANITIZE_ADDRESS__)
TEST_CASE("files: out of memory (ulimit -v) ends mast run with a message, not SIGABRT") {
  // (not under AddressSanitizer, whose shadow memory needs terabytes of address space)
  const fs::path dir = fresh_dir("robustness/hostile/memory");
  json j = demo();
  const json flier = j["payloads"][5];
  j["payloads"] = json::array();
  j.erase("separation_sequences");
  for (int i = 0; i < 1000; ++i) {
    json p = flier;
    p["name"] = "flier_" + std::to_string(i);
    p["initial_lvlh"]["pos_m"] = {0, 0, -20.0 - i};
    j["payloads"].push_back(p);
  }
  j["simulation"]["t_end_s"] = 10;
  write_text(dir / "many.json", j.dump());
  const ShellResult r = run_limited("ulimit -v 150000", "run " + sh_quote((dir / "many.json").string()) +
                                                            " --quiet --out " + sh_quote((dir / "out").string()),
                                    dir);
  CHECK_MESSAGE(r.signal == 0, "ended by signal " << r.signal << ": " << r.err);
  CHECK(r.status == 2);
  CHECK_MESSAGE(r.err.find("out of memory") != std::string::npos, r.err);
  CHECK_FALSE(fs::exists(dir / "out" / "summary.json"));
}
#endif

TEST_CASE("files: a full disk (file size limit) in mast mc names the cause and resume completes it") {
  const fs::path dir = fresh_dir("robustness/hostile/mc_full");
  write_text(dir / "s.json", mast::test::small_campaign_scenario_json(
                                 R"([{"target": "*", "parameter": "t_sep_s", "sigma": 0.5}])", 30.0));
  const std::string sc = sh_quote((dir / "s.json").string());
  const std::string args = "mc " + sc + " --runs 40 --threads 2 --quiet --out " +
                           sh_quote((dir / "mc").string());
  // 16 blocks of 512 bytes: runs.csv fills up after a few rows
  const ShellResult r = run_limited("ulimit -f 16", args, dir);
  CHECK_MESSAGE(r.signal == 0, "ended by signal " << r.signal << ": " << r.err);
  CHECK(r.status == 2);
  CHECK_MESSAGE(r.err.find("runs.csv: File too large") != std::string::npos, r.err);
  CHECK(r.err.find("--resume") != std::string::npos);
  // no worker announced an interrupt that nobody asked for
  CHECK(r.err.find("interrupted") == std::string::npos);
  const Cli resumed = run_mast(args + " --resume", dir);
  REQUIRE_MESSAGE(resumed.status == 0, resumed.err);
  REQUIRE(run_mast("mc " + sc + " --runs 40 --threads 1 --quiet --out " +
                       sh_quote((dir / "ref").string()), dir).status == 0);
  CHECK(read_text(dir / "mc" / "runs.csv") == read_text(dir / "ref" / "runs.csv"));
}

TEST_CASE("dispersion bounds: a truncation that keeps almost no draw fails the draw, naming the entry") {
  // the loader refuses truncate_sigma < 0.1 (catalogue); a scenario built in code is bounded too
  const mast::LoadResult r = mast::load_scenario_text(mast::test::small_campaign_scenario_json(
      R"([{"target": "*", "parameter": "t_sep_s", "sigma": 0.5},
          {"target": "sat_a", "parameter": "mass_kg", "sigma": 0.01, "relative": true, "truncate_sigma": 1}])"));
  REQUIRE(r.ok());
  auto sc = std::make_shared<mast::Scenario>(*r.scenario);
  sc->dispersions.entries[1].truncate_sigma = 1e-300;
  mast::DrawRecord rec;
  const auto t0 = std::chrono::steady_clock::now();
  std::string what;
  try {
    mast::apply_dispersions(*sc, 1, 0, rec);
  } catch (const mast::DispersionError& e) {
    what = e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK_MESSAGE(what.find("/dispersions/1 (mass_kg of sat_a): truncate_sigma 1e-300: more than 10000 draws") == 0, what);
  CHECK(what.find("truncate_sigma 1e-300") != std::string::npos);
  CHECK(wall < 5.0);
  // at the smallest accepted truncation every draw succeeds, within it
  sc->dispersions.entries[1].truncate_sigma = mast::kMinTruncateSigma;
  for (int run = 0; run < 50; ++run) {
    const auto d = mast::apply_dispersions(*sc, 1, run, rec);
    const double m0 = r.scenario->payloads[0].mass.mass_kg;
    CHECK(std::abs(d->payloads[0].mass.mass_kg - m0) <= 0.1 * 0.01 * m0 * (1 + 1e-12));
  }
}

TEST_CASE("numerics inside ODE: inputs that sent a NaN into ODE end with a message, never SIGABRT") {
  const fs::path dir = fresh_dir("robustness/hostile/ode");
  const std::string single =
      sh_quote((fs::path(MAST_SOURCE_DIR) / "scenarios" / "single_separation.json").string());
  // --t-end 1e-200: a step ODE cannot take (1 / h overflows); refused as a usage error
  const Cli tiny = run_mast("run " + single + " --t-end 1e-200 --quiet --out " +
                                sh_quote((dir / "tiny").string()), dir);
  CHECK(tiny.status == 64);
  CHECK(tiny.err.find("--t-end needs a number of seconds >= 1e-06 (got '1e-200')") != std::string::npos);
  // the same end time in the file, and drag of cd 1e300 on 1e300 m^2: refused at check time
  json j = json::parse(read_text(fs::path(MAST_SOURCE_DIR) / "scenarios" / "single_separation.json"));
  j["simulation"]["t_end_s"] = 1e-200;
  write_text(dir / "t_end.json", j.dump());
  const Cli t_end = run_mast("run " + sh_quote((dir / "t_end.json").string()) + " --quiet --out " +
                                 sh_quote((dir / "t_end").string()), dir);
  CHECK(t_end.status == 2);
  CHECK(t_end.err.find("/simulation/t_end_s: must be >= 1e-06 s (got 1e-200)") != std::string::npos);
  j = json::parse(read_text(fs::path(MAST_SOURCE_DIR) / "scenarios" / "single_separation.json"));
  j["simulation"]["environment"]["drag"] = true;
  j["upper_stage"]["cd"] = 1e300;
  j["upper_stage"]["drag_area_m2"] = 1e300;
  write_text(dir / "drag.json", j.dump());
  const Cli drag = run_mast("check " + sh_quote((dir / "drag.json").string()), dir);
  CHECK(drag.status == 2);
  CHECK(drag.err.find("/upper_stage/cd: must be in [0, 100] (got 1e+300)") != std::string::npos);
  CHECK(drag.err.find("/upper_stage/drag_area_m2: must be in [0, 1000000] (got 1e+300)") != std::string::npos);
}

TEST_CASE("dispersion bounds: absurd sigmas give failed runs and the campaign goes on") {
  // a mass sigma of 1e300 killed a worker with SIGABRT (its draws of ~4e299 kg bypassed the
  // loader's 1e9 kg); a spring force sigma of 1e300 would send 1e300 N into ODE
  const fs::path dir = fresh_dir("robustness/hostile/sigma");
  write_text(dir / "mass.json", mast::test::small_campaign_scenario_json(
                                    R"([{"target": "sat_a", "parameter": "mass_kg", "sigma": 1e300}])", 30.0));
  write_text(dir / "force.json", mast::test::small_campaign_scenario_json(
                                     R"([{"target": "sat_a", "parameter": "f_max_n", "sigma": 1e300}])", 30.0));
  for (const char* name : {"mass", "force"}) {
    INFO(name);
    const Cli mc = run_mast("mc " + sh_quote((dir / (std::string(name) + ".json")).string()) +
                                " --runs 4 --threads 2 --quiet --out " +
                                sh_quote((dir / (std::string(name) + "_mc")).string()), dir);
    REQUIRE_MESSAGE(mc.status == 0, mc.err);
    const std::string runs = read_text(dir / (std::string(name) + "_mc") / "runs.csv");
    int failed = 0, rows = 0;
    std::istringstream in(runs);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      ++rows;
      failed += line.find(",numerical_failure,") != std::string::npos;
      if (std::string(name) == "mass")
        CHECK(line.find("/dispersions/0 (mass_kg of sat_a): dispersion of sat_a.mass_kg: more than 10000 draws broke its rules") != std::string::npos);
    }
    CHECK(rows == 4);
    CHECK(failed >= 3);
    CHECK(runs.find("signal") == std::string::npos);
  }
}

TEST_CASE("below ground: a body that reaches the Earth's surface ends the run, exit 3") {
  // 50 km, drag on, 10 m^2 per 100 kg-class body: the bodies re-enter within a minute; they
  // flew on through the Earth and the run said "completed"
  const fs::path dir = fresh_dir("robustness/hostile/ground");
  json j = json::parse(read_text(fs::path(MAST_SOURCE_DIR) / "scenarios" / "single_separation.json"));
  j["upper_stage"]["initial"]["orbit"]["altitude_m"] = 50e3;
  j["simulation"]["environment"]["drag"] = true;
  j["simulation"]["t_end_s"] = 600;
  j["upper_stage"]["drag_area_m2"] = 10;
  j["payloads"][0]["drag_area_m2"] = 10;
  j.erase("dispersions");
  write_text(dir / "low.json", j.dump());
  const Cli run = run_mast("run " + sh_quote((dir / "low.json").string()) + " --quiet --out " +
                               sh_quote((dir / "out").string()), dir);
  CHECK(run.status == 3);
  CHECK_MESSAGE(run.err.find("is below the Earth's surface at t = ") != std::string::npos, run.err);
  const json s = json::parse(read_text(dir / "out" / "summary.json"));
  CHECK(s["status"] == "numerical_failure");
  const std::string msg = s["message"];
  CHECK((msg.find("upper_stage is below") == 0 || msg.find("sat is below") == 0 ||
         msg.find(" is below the Earth's surface at t = ") != std::string::npos));
  CHECK(s["simulated_time_s"].get<double>() < 600.0);
  CHECK(fs::exists(dir / "out" / "trajectory.csv"));
}
