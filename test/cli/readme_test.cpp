// The README's command-line facts stay true: its invalid-input example is what `mast check`
// prints for that input (the upper stage's mass -5 kg, payload 1 separated after the end, in
// scenarios/separation_demo.json), the shipped scenarios it lists are the scenarios/ files, and
// `make clean` leaves out/ alone.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace mast::test;

namespace {

std::string source(const std::string& rel) {
  return read_text(fs::path(MAST_SOURCE_DIR) / rel);
}

// the lines of the README's fenced block that follows `marker`
std::vector<std::string> block_after(const std::string& text, const std::string& marker) {
  std::vector<std::string> out;
  const auto at = text.find(marker);
  if (at == std::string::npos) return out;
  const auto open = text.find("```\n", at);
  const auto close = text.find("```", open + 4);
  std::istringstream in(text.substr(open + 4, close - open - 4));
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("README: the invalid-input example is mast check's output") {
  const auto lines = block_after(source("README.md"), "all errors at once:");
  REQUIRE(lines.size() >= 2);
  auto sc = nlohmann::ordered_json::parse(source("scenarios/separation_demo.json"));
  sc["upper_stage"]["mass_kg"] = -5;
  sc["payloads"][1]["separation"]["t_sep_s"] = 7000;
  const fs::path d = fresh_dir("cli/readme");
  std::ofstream(d / "bad.json") << sc.dump(1);
  const CliResult r = run_mast("check " + sh_quote((d / "bad.json").string()), d);
  CHECK(r.status == 2);
  for (const std::string& l : lines) {
    const std::string expected =
        (d / "bad.json").string() + l.substr(std::string("bad.json").size());
    CHECK_MESSAGE(r.err.find(expected) != std::string::npos,
                  "README line not printed: " << l << "\nmast check printed:\n"
                                              << r.err);
  }
}

TEST_CASE("README lists every shipped scenario; make clean keeps out/") {
  const std::string readme = source("README.md");
  for (const auto& e : fs::directory_iterator(fs::path(MAST_SOURCE_DIR) / "scenarios")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".json" || name.ends_with("_aocs.json")) continue;
    CHECK_MESSAGE(readme.find("`" + name + "`") != std::string::npos,
                  name << " is not in the README");
  }
  const std::string mk = source("Makefile");
  const auto clean = mk.find("\nclean:");
  REQUIRE(clean != std::string::npos);
  const std::string recipe = mk.substr(clean, mk.find("\n\n", clean + 1) - clean);
  CHECK(recipe.find(" out") == std::string::npos);
}
