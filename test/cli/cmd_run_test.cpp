// mast run --t-end: the run ends where asked, earlier or later than the scenario, with a note
// saying which; a later end must pass the loader's rules.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using mast::test::CliResult;
using mast::test::fresh_dir;
using mast::test::read_text;
using mast::test::run_mast;
using mast::test::sh_quote;
using mast::test::write_text;

// 20 s of coast with 1 s steps; a free flier 20 m above the stage
const char* const kCoast = R"({
  "schema_version": 1,
  "name": "t_end_coast",
  "simulation": { "t_end_s": 20, "output_dt_s": 10 },
  "upper_stage": {
    "mass_kg": 1000,
    "moi_kgm2": [1000, 1100, 900],
    "initial": { "orbit": { "altitude_m": 700000, "inclination_deg": 98 } }
  },
  "payloads": [
    { "name": "flier", "mass_kg": 5, "moi_kgm2": [0.05, 0.05, 0.04],
      "initial_lvlh": { "pos_m": [0, 0, -20], "vel_mps": [0.1, 0, 0] } }
  ]
})";

double end_time(const fs::path& out) {
  return nlohmann::json::parse(read_text(out / "summary.json")).at("t_end_s").get<double>();
}

}  // namespace

TEST_CASE("cmd_run: --t-end lengthens and shortens a run, and says so") {
  const fs::path dir = fresh_dir("cmd_run_t_end");
  write_text(dir / "s.json", kCoast);
  const std::string s = sh_quote((dir / "s.json").string());

  const CliResult longer =
      run_mast("run " + s + " --out " + sh_quote((dir / "long").string()) + " --t-end 45", dir);
  REQUIRE(longer.status == 0);
  CHECK(end_time(dir / "long") == 45.0);
  CHECK(longer.out.find("--t-end 45 s lengthens the run (the scenario ends at 20 s)") !=
        std::string::npos);

  const CliResult shorter =
      run_mast("run " + s + " --out " + sh_quote((dir / "short").string()) + " --t-end 7", dir);
  REQUIRE(shorter.status == 0);
  CHECK(end_time(dir / "short") == 7.0);
  CHECK(shorter.out.find("shortens the run") != std::string::npos);

  // the scenario's own end: no note
  const CliResult same =
      run_mast("run " + s + " --out " + sh_quote((dir / "same").string()) + " --t-end 20", dir);
  REQUIRE(same.status == 0);
  CHECK(same.out.find("note:") == std::string::npos);
}

TEST_CASE("cmd_run: a later end beyond the loader's limits is refused with the rule") {
  const fs::path dir = fresh_dir("cmd_run_t_end_limits");
  write_text(dir / "s.json", kCoast);
  const std::string s = sh_quote((dir / "s.json").string());
  // 2e7 s is past the 1e7 s limit of t_end_s
  const CliResult r =
      run_mast("run " + s + " --out " + sh_quote((dir / "o").string()) + " --t-end 2e7", dir);
  CHECK(r.status == 2);
  CHECK_MESSAGE(r.err.find("with --t-end 20000000") != std::string::npos, r.err);
  CHECK(r.err.find("/simulation/t_end_s: must be <= 10000000 s (got 20000000)") != std::string::npos);
  CHECK(!fs::exists(dir / "o" / "summary.json"));
}
