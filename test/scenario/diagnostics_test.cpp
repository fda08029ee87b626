// Input diagnostics (scenario/diagnostics.cpp): "path: message", numbers as messages show them.

#include "scenario/diagnostics.hpp"

#include <doctest/doctest.h>

#include <string>

TEST_CASE("diagnostics: format as 'path: message'") {
  CHECK(mast::format_diagnostic({"/payloads/3/mass_kg", "must be > 0 (got -1)"}) ==
        "/payloads/3/mass_kg: must be > 0 (got -1)");
  CHECK(mast::format_diagnostic({"", "malformed JSON"}) == "malformed JSON");
}

TEST_CASE("diagnostics: a control character from the file is never printed raw") {
  CHECK(mast::format_diagnostic({"/payloads/0/name", "bad name \"a\nb\""}) ==
        "/payloads/0/name: bad name \"a\\nb\"");
}

TEST_CASE("diagnostics: numbers keep 12 significant digits") {
  CHECK(mast::format_number(-1) == "-1");
  CHECK(mast::format_number(0.25) == "0.25");
  CHECK(mast::format_number(1e20) == "1e+20");
  CHECK(mast::format_number(1.0 / 3.0) == "0.333333333333");
  CHECK(mast::format_number(123456789012345.0) == "1.23456789012e+14");
}

TEST_CASE("diagnostics: the collection keeps the order of the problems found") {
  mast::Diagnostics d;
  CHECK(d.empty());
  d.add("/b", "second");
  d.add("/a", "first");
  REQUIRE(d.items().size() == 2);
  CHECK(d.items()[0].path == "/b");
  CHECK(d.items()[1].message == "first");
}
