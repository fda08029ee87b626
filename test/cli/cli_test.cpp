// Tests of the `mast` command line: exit statuses, error lines naming the file and JSON path,
// and the outputs of `mast run`. They run the built binary (MAST_CLI_PATH).

#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mc/mc_scenarios.hpp"
#include "mc/runs_table.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using mast::test::fresh_dir;
using mast::test::read_text;
using mast::test::write_text;
using mast::test::CliResult;
using mast::test::run_mast;
using mast::test::sh_quote;


// a small valid scenario: one attached payload released at 5 s, one free flier, 20 s
const char* const kTiny = R"({
  "schema_version": 1,
  "name": "cli_tiny",
  "simulation": { "t_end_s": 20, "output_dt_s": 10 },
  "upper_stage": {
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "initial": {
      "orbit": { "altitude_m": 700000, "inclination_deg": 98 },
      "rate_body_dps": [1, 0, 0]
    }
  },
  "payloads": [
    { "name": "sat", "mass_kg": 100, "moi_kgm2": [10, 11, 9],
      "attachment": { "point_us_m": [0, 0, 2], "normal_us": [0, 0, 1] },
      "separation": { "t_sep_s": 5 } },
    { "name": "flier", "mass_kg": 5, "moi_kgm2": [0.05, 0.05, 0.04],
      "initial_lvlh": { "pos_m": [0, 0, -20], "vel_mps": [0.1, 0, 0] } }
  ]
})";

}  // namespace

TEST_CASE("cli: --version") {
  const fs::path dir = fresh_dir("cli_version");
  const CliResult r = run_mast("--version", dir);
  CHECK(r.status == 0);
  CHECK(r.out.rfind("mast ", 0) == 0);
}

TEST_CASE("cli: check accepts the shipped scenario") {
  const fs::path dir = fresh_dir("cli_check_ok");
  const CliResult r = run_mast(
      "check " + sh_quote(std::string(MAST_SOURCE_DIR) + "/scenarios/separation_demo.json"),
      dir);
  CHECK_MESSAGE(r.status == 0, r.err);
  CHECK(r.out.find("ok") != std::string::npos);
  CHECK(r.out.find("table4_separation_demo") != std::string::npos);
  CHECK(r.err.empty());
}

TEST_CASE("cli: check reports every error as FILE: /json/path: message and exits 2") {
  const fs::path dir = fresh_dir("cli_check_bad");
  nlohmann::json j = nlohmann::json::parse(kTiny);
  j["upper_stage"]["mass_kg"] = -1;
  j["payloads"][1]["bogus_key"] = 1;
  const std::string file = (dir / "bad.json").string();
  write_text(file, j.dump(2));
  const CliResult r = run_mast("check " + sh_quote(file), dir);
  CHECK(r.status == 2);
  CHECK_MESSAGE(
      r.err.find(file + ": /upper_stage/mass_kg: must be > 0 (got -1)") != std::string::npos,
      r.err);
  CHECK_MESSAGE(r.err.find(file + ": /payloads/1/bogus_key: unknown key") != std::string::npos,
                r.err);
  CHECK(r.err.find(file + ": 2 errors") != std::string::npos);
  CHECK(r.out.find("ok") == std::string::npos);
}

TEST_CASE("cli: check on malformed, missing and non-scenario input exits 2") {
  const fs::path dir = fresh_dir("cli_check_malformed");
  const std::string file = (dir / "malformed.json").string();
  write_text(file, "{\n  \"schema_version\": 1,\n  \"mass_kg\": 1e400\n}\n");
  CliResult r = run_mast("check " + sh_quote(file), dir);
  CHECK(r.status == 2);
  CHECK_MESSAGE(
      r.err.find(file + ": /mass_kg: number 1e400 is out of range (line 3") != std::string::npos,
      r.err);

  const std::string missing = (dir / "missing.json").string();
  r = run_mast("check " + sh_quote(missing), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find(missing + ": cannot open scenario file") != std::string::npos);

  r = run_mast("check " + sh_quote(dir.string()), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("is a directory") != std::string::npos);
}

TEST_CASE("cli: usage errors exit 64") {
  const fs::path dir = fresh_dir("cli_usage");
  CHECK(run_mast("", dir).status == 64);
  CHECK(run_mast("check", dir).status == 64);
  CHECK(run_mast("no-such-command", dir).status == 64);
}

TEST_CASE("cli: run writes summary.json, trajectory.csv and events.csv") {
  const fs::path dir = fresh_dir("cli_run");
  const fs::path file = dir / "tiny.json";
  write_text(file, kTiny);
  const fs::path out = dir / "out";
  const CliResult r =
      run_mast("run " + sh_quote(file.string()) + " --out " + sh_quote(out.string()), dir);
  REQUIRE_MESSAGE(r.status == 0, r.err);
  for (const char* name : {"summary.json", "trajectory.csv", "events.csv"}) {
    INFO("output: " << std::string(name));
    CHECK(fs::is_regular_file(out / name));
    CHECK(fs::file_size(out / name) > 0);
  }
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  CHECK(summary.at("scenario") == "cli_tiny");
  // samples at 0, 10 and 20 s, for each of the three bodies, after a header
  const std::string traj = read_text(out / "trajectory.csv");
  CHECK(traj.rfind("t_s,", 0) == 0);
  std::size_t lines = 0;
  for (char c : traj) lines += c == '\n' ? 1 : 0;
  CHECK(lines >= 1 + 3 * 3);
  CHECK(traj.find(",flier,") != std::string::npos);
}

TEST_CASE("cli: run --t-end goes through the scenario's rules") {
  const fs::path dir = fresh_dir("cli_run_t_end");
  const fs::path file = dir / "tiny.json";
  write_text(file, kTiny);
  // shorter: the run ends there (the release at 5 s does not happen before 3 s)
  const fs::path out = dir / "short";
  CliResult r = run_mast("run " + sh_quote(file.string()) + " --quiet --t-end 3 --out " +
                             sh_quote(out.string()),
                         dir);
  REQUIRE_MESSAGE(r.status == 0, r.err);
  const nlohmann::json summary = nlohmann::json::parse(read_text(out / "summary.json"));
  CHECK(summary.at("t_end_s").get<double>() == 3.0);
  CHECK(summary.at("simulated_time_s").get<double>() == 3.0);
  // beyond the rules' bound on the end time: exit 2 naming the value's path and the option
  r = run_mast("run " + sh_quote(file.string()) + " --quiet --t-end 2e7 --out " +
                   sh_quote((dir / "long").string()),
               dir);
  CHECK(r.status == 2);
  CHECK(r.err.find("--t-end 20000000") != std::string::npos);
  CHECK(r.err.find("/simulation/t_end_s: must be <= 10000000 s") != std::string::npos);
  CHECK(!fs::exists(dir / "long" / "summary.json"));
}

TEST_CASE("cli: run on an invalid scenario exits 2 and writes nothing") {
  const fs::path dir = fresh_dir("cli_run_bad");
  nlohmann::json j = nlohmann::json::parse(kTiny);
  j["simulation"]["t_end_s"] = 0;
  const fs::path file = dir / "bad.json";
  write_text(file, j.dump());
  const fs::path out = dir / "out";
  const CliResult r =
      run_mast("run " + sh_quote(file.string()) + " --out " + sh_quote(out.string()), dir);
  CHECK(r.status == 2);
  CHECK(r.err.find(file.string() + ": /simulation/t_end_s: must be > 0") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "summary.json"));
}

TEST_CASE("cli: an edited AOCS file makes mc --resume and replay refuse, naming the file") {
  const fs::path dir = fresh_dir("cli_aocs_digest");
  nlohmann::json j = nlohmann::json::parse(mast::test::small_campaign_scenario_json("", 30.0));
  j["aocs"] = {{"file", "aocs.json"}};
  write_text(dir / "scenario.json", j.dump());
  const auto aocs = [](double wn) {
    return nlohmann::json{{"controller", {{"natural_frequency_radps", wn}}},
                          {"attitude", {{{"t_s", 0}, {"mode", "lvlh_hold"}}}}}
        .dump();
  };
  write_text(dir / "aocs.json", aocs(0.05));
  // the scenario named relative to the working directory (replay names it by its absolute path)
  const std::string sc =
      sh_quote(fs::relative(dir / "scenario.json", fs::current_path()).string());
  const std::string out = sh_quote((dir / "camp").string());
  CliResult r = run_mast("mc " + sc + " --runs 2 --threads 1 --quiet --out " + out, dir);
  REQUIRE_MESSAGE(r.status == 0, r.err);
  // unchanged inputs: resume and replay go ahead
  r = run_mast("replay " + out + " --run 1 --quiet --out " +
                   sh_quote((dir / "replay_ok").string()),
               dir);
  CHECK_MESSAGE(r.status == 0, r.err);
  // the AOCS file changes: both refuse with exit 2 and name it
  write_text(dir / "aocs.json", aocs(0.06));
  r = run_mast("mc " + sc + " --runs 2 --threads 1 --quiet --resume --out " + out, dir);
  CHECK(r.status == 2);
  CHECK_MESSAGE(r.err.find("aocs.json changed") != std::string::npos, r.err);
  r = run_mast("replay " + out + " --run 1 --quiet --out " +
                   sh_quote((dir / "replay_bad").string()),
               dir);
  CHECK(r.status == 2);
  CHECK_MESSAGE(r.err.find("aocs.json changed") != std::string::npos, r.err);
}

TEST_CASE("cli: a campaign with AOCS sensing noise only: its rows differ, replay gives each") {
  const fs::path dir = fresh_dir("cli_aocs_noise");
  nlohmann::json j = nlohmann::json::parse(mast::test::small_campaign_scenario_json("", 30.0));
  j["aocs"] = {{"attitude", {{{"t_s", 0}, {"mode", "lvlh_hold"}}}},
               {"sensing", {{"attitude_noise_deg", 0.5}, {"rate_noise_dps", 0.05}, {"seed", 3}}}};
  write_text(dir / "scenario.json", j.dump());
  const fs::path camp = dir / "camp";
  CliResult r = run_mast("mc " + sh_quote((dir / "scenario.json").string()) +
                             " --runs 3 --threads 1 --quiet --out " + sh_quote(camp.string()),
                         dir);
  REQUIRE_MESSAGE(r.status == 0, r.err);
  // the rows without the wall-clock columns, and without the run index and seed
  const auto rows_of = [](const std::string& csv) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(csv);
    std::string line;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
      const std::vector<std::string> f = mast::split_csv_line(line);
      if (header.empty()) {
        header = f;
        continue;
      }
      std::vector<std::string> kept;
      for (size_t k = 2; k < f.size(); ++k)
        if (header[k].find("wall") == std::string::npos) kept.push_back(f[k]);
      rows.push_back(kept);
    }
    return rows;
  };
  const auto rows = rows_of(read_text(camp / "runs.csv"));
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] != rows[1]);
  CHECK(rows[1] != rows[2]);
  CHECK(rows[0] != rows[2]);
  for (int k = 0; k < 3; ++k) {
    const fs::path out = dir / ("replay_" + std::to_string(k));
    r = run_mast("replay " + sh_quote(camp.string()) + " --run " + std::to_string(k) +
                     " --quiet --out " + sh_quote(out.string()),
                 dir);
    REQUIRE_MESSAGE(r.status == 0, r.err);
    const auto replayed = rows_of(read_text(out / "run.csv"));
    REQUIRE(replayed.size() == 1);
    CHECK(replayed[0] == rows[static_cast<size_t>(k)]);
  }
}
