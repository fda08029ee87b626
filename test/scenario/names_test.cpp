// The rules for names in a scenario (engine/scenario/names.cpp).

#include <doctest/doctest.h>

#include <string>

#include "scenario/names.hpp"

TEST_CASE("names: body names are short and of letters, digits, '_' and '-'") {
  for (const char* ok : {"upper_stage", "mini_sat", "CubeSat-3", "a", "A-b_", "0"})
    CHECK_MESSAGE(mast::body_name_violation(ok).empty(), ok);
  CHECK(mast::body_name_violation(std::string(64, 'n')).empty());
  CHECK(mast::body_name_violation("") == "must not be empty");
  CHECK(mast::body_name_violation(std::string(65, 'n')).find("must be at most 64 characters long (got 65") == 0);
  // every separator of runs.csv columns and of pairs, and every other punctuation, is refused
  for (const char* bad : {"a,b", "a;b", "x/y", "x.mass_kg", "a b", "a\"b", "a\nb", "tab\t", "caf\xc3\xa9"}) {
    INFO(bad);
    CHECK(mast::body_name_violation(bad).find("a body name may hold only ASCII letters") == 0);
  }
  CHECK(mast::body_name_violation("a,b").find("character 2 \",\"") != std::string::npos);
  // the name is quoted escaped and cut
  CHECK(mast::body_name_violation("ev\nil").find("(got \"ev\\nil\"") != std::string::npos);
  CHECK(mast::body_name_violation(std::string(100000, 'q')).size() < 300);
}

TEST_CASE("names: other names are bounded and free of control characters") {
  CHECK(mast::name_violation("adapter ring (top)").empty());
  CHECK(mast::name_violation("caf\xc3\xa9").empty());
  CHECK(mast::name_violation("") == "must not be empty");
  CHECK(mast::name_violation(std::string(65, 'm')).find("must be at most 64 characters") == 0);
  CHECK(mast::name_violation(std::string(128, 's'), mast::kMaxScenarioNameChars).empty());
  CHECK(mast::name_violation(std::string(129, 's'), mast::kMaxScenarioNameChars).find("must be at most 128") == 0);
  CHECK(mast::name_violation("demo\x1b[2J") == "must not hold control characters (got \"demo\\e[2J\")");
}
