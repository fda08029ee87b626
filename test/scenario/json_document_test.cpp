// Parsing scenario JSON (scenario/json_document.cpp): duplicate keys reported at their JSON
// Pointer (the document still read), malformed text at its line and column, a number beyond a
// double and a nesting beyond 64 levels refused without a crash; parse_json_checked prefixes
// the paths of an embedded document.

#include <doctest/doctest.h>

#include <string>

#include "scenario/loader_checks.hpp"

#include "scenario/read_sections.hpp"

using namespace mast;
using nlohmann::json;

static std::string at(const Diagnostics& d, const std::string& path) {
  return test::message_at(d.items(), path);
}

TEST_CASE("parse_document: a good document as nlohmann reads it") {
  const std::string text = R"({"a": [1, {"b": true}, "x"], "c": {"d": -2.5e3}, "e": null})";
  Diagnostics d;
  json out;
  REQUIRE(detail::parse_document(text, d, out));
  CHECK(d.empty());
  CHECK(out == json::parse(text));
}

TEST_CASE("parse_document: duplicate keys at their paths, the document still read") {
  Diagnostics d;
  json out;
  CHECK(detail::parse_document(R"({"a": 1, "p": [{"m": 1, "m": 2}], "a": 3, "x/y": {"k": 0, "k": 1}})",
                               d, out));
  CHECK(at(d, "/a") == "duplicate key (each key may appear once)");
  CHECK(at(d, "/p/0/m") == "duplicate key (each key may appear once)");
  CHECK(at(d, "/x~1y/k") == "duplicate key (each key may appear once)");
  CHECK(d.items().size() == 3);
  CHECK(out.contains("p"));
}

TEST_CASE("parse_document: malformed text, huge numbers and deep nesting are errors") {
  {
    Diagnostics d;
    json out;
    CHECK_FALSE(detail::parse_document("{\n  \"a\": 1,\n  \"b\": }\n", d, out));
    REQUIRE(d.items().size() == 1);
    CHECK(d.items()[0].path.empty());
    CHECK(d.items()[0].message.find("malformed JSON at line 3, column") == 0);
  }
  {
    Diagnostics d;
    json out;
    CHECK_FALSE(detail::parse_document("{\"m\": {\"mass_kg\": 1e400}}", d, out));
    CHECK(at(d, "/m/mass_kg").find("number 1e400 is out of range (line 1, column") == 0);
  }
  {
    std::string deep;
    for (int i = 0; i < 65; ++i) deep += "[";
    for (int i = 0; i < 65; ++i) deep += "]";
    Diagnostics d;
    json out;
    CHECK_FALSE(detail::parse_document(deep, d, out));
    REQUIRE(d.items().size() == 1);
    CHECK(d.items()[0].message == "JSON nesting deeper than 64 levels");
    // 64 levels are fine
    std::string ok;
    for (int i = 0; i < 64; ++i) ok += "[";
    for (int i = 0; i < 64; ++i) ok += "]";
    Diagnostics e;
    CHECK(detail::parse_document(ok, e, out));
    CHECK(e.empty());
  }
  {
    Diagnostics d;
    json out;
    CHECK_FALSE(detail::parse_document("", d, out));
    CHECK(d.items().size() == 1);
  }
}

TEST_CASE("parse_json_checked: an embedded document's paths under a prefix") {
  Diagnostics d;
  json out;
  // (unlike the scenario itself, an embedded document with a duplicate key is refused)
  CHECK_FALSE(detail::parse_json_checked(R"({"controller": {"k": 1, "k": 2}})", "/aocs", d, out));
  CHECK(at(d, "/aocs/controller/k") == "duplicate key (each key may appear once)");
  Diagnostics e;
  CHECK(detail::parse_json_checked(R"({"controller": {"k": 1}})", "/aocs", e, out));
  CHECK(e.empty());
  CHECK(out["controller"]["k"] == 1);
}

TEST_CASE("parse_utc_epoch: real calendar dates only") {
  double jd = 0.0;
  REQUIRE(detail::parse_utc_epoch("2000-01-01T12:00:00Z", jd));
  CHECK(jd == doctest::Approx(2451545.0).epsilon(1e-15));  // J2000.0
  REQUIRE(detail::parse_utc_epoch("2026-03-21T06:00:00.500Z", jd));
  // 2026-03-21 00:00 UTC is JD 2461120.5 (Meeus 7.1); + 6 h 0.5 s
  CHECK(jd == doctest::Approx(2461120.5 + (6.0 * 3600.0 + 0.5) / 86400.0).epsilon(1e-15));
  // the trailing Z may be left out (the key says UTC); a leap year has its 29 February
  double jd_z = 0.0;
  REQUIRE(detail::parse_utc_epoch("2026-01-01T00:00:00", jd));
  REQUIRE(detail::parse_utc_epoch("2026-01-01T00:00:00Z", jd_z));
  CHECK(jd == jd_z);
  CHECK(detail::parse_utc_epoch("2024-02-29T00:00:00Z", jd));
  for (const char* bad : {"2026-02-29T00:00:00Z", "2026-13-01T00:00:00Z", "2026-01-01T24:00:00Z",
                          "2026-01-01 00:00:00Z", "2026-01-01T00:00:00.Z", "2026-01-01T00:00:00ZZ",
                          "yesterday", ""}) {
    INFO(bad);
    CHECK_FALSE(detail::parse_utc_epoch(bad, jd));
  }
}
