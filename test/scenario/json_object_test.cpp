// JsonObject (scenario/json_object.hpp): typed reads that record each broken rule at its JSON
// Pointer instead of throwing, and finish() naming every key no read asked for.

#include "scenario/json_object.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <string>

#include "scenario/loader_checks.hpp"

using namespace mast;
using nlohmann::json;

static std::string at(const Diagnostics& d, const std::string& path) {
  return test::message_at(d.items(), path);
}

TEST_CASE("JsonObject: typed reads of good values record nothing") {
  const json j = json::parse(R"({"n": 2.5, "i": -7, "s": "x", "b": false, "v": [1, 2, 3],
                                 "q": [0.5, 0.5, 0.5, 0.5000001], "o": {"k": 1}, "a": [1]})");
  Diagnostics d;
  JsonObject o(j, "/sec", d);
  CHECK(o.valid());
  CHECK(*o.number("n", true) == 2.5);
  CHECK(*o.integer("i", true) == -7);
  CHECK(*o.string("s", true) == "x");
  CHECK(*o.boolean("b", true) == false);
  CHECK(*o.vec3("v", true) == Vec3(1, 2, 3));
  const Quat q = *o.quat_wxyz("q", true);
  CHECK(q.norm() == doctest::Approx(1.0).epsilon(1e-15));  // normalised
  JsonObject inner = o.object("o", true);
  CHECK(*inner.number("k", true) == 1.0);
  inner.finish();
  CHECK(o.array("a", true)->size() == 1);
  CHECK(o.number_or("missing", 4.0) == 4.0);
  o.finish();
  CHECK_MESSAGE(d.empty(), (d.empty() ? "" : format_diagnostic(d.items().front())));
}

TEST_CASE("JsonObject: each broken rule at its path, with the value found") {
  const json j = json::parse(R"({"n": "3", "i": 1.0, "big": 18446744073709551615, "s": 4,
                                 "b": 1, "v": [1, 2], "w": [1, "x", 3], "q": [1, 1, 0, 0],
                                 "o": 5, "a": {}, "neg": -1, "zero": 0, "r": 11,
                                 "a/b~c": 1})");
  Diagnostics d;
  JsonObject o(j, "/sec", d);
  CHECK_FALSE(o.number("n", true));
  CHECK_FALSE(o.integer("i", true));
  CHECK_FALSE(o.integer("big", true));
  CHECK_FALSE(o.string("s", true));
  CHECK_FALSE(o.boolean("b", true));
  CHECK_FALSE(o.vec3("v", true));
  CHECK_FALSE(o.vec3("w", true));
  CHECK_FALSE(o.quat_wxyz("q", true));
  CHECK_FALSE(o.object("o", true).valid());
  CHECK(o.array("a", true) == nullptr);
  CHECK_FALSE(o.number("absent", true));
  CHECK_FALSE(o.check_non_negative("neg", o.number("neg", true)));
  CHECK_FALSE(o.check_positive("zero", o.number("zero", true)));
  CHECK_FALSE(o.check_range("r", o.number("r", true), 0.0, 10.0));
  CHECK(o.check_positive("absent_too", std::nullopt));  // a missing value breaks no rule
  o.finish();
  CHECK(at(d, "/sec/n") == "must be a number (got a string)");
  CHECK(at(d, "/sec/i") == "must be an integer (got 1.0)");
  CHECK(at(d, "/sec/big") == "is out of range (got 18446744073709551615)");
  CHECK(at(d, "/sec/s") == "must be a string (got a number)");
  CHECK(at(d, "/sec/b") == "must be true or false (got a number)");
  CHECK(at(d, "/sec/v") == "must be an array of 3 numbers (got 2 elements)");
  CHECK(at(d, "/sec/w/1") == "must be a number (got a string)");
  CHECK(at(d, "/sec/q").find("must be a unit quaternion (w, x, y, z) (got norm 1.414") == 0);
  CHECK(at(d, "/sec/o") == "must be an object (got a number)");
  CHECK(at(d, "/sec/a") == "must be an array (got an object)");
  CHECK(at(d, "/sec/absent") == "is required");
  CHECK(at(d, "/sec/neg") == "must be >= 0 (got -1)");
  CHECK(at(d, "/sec/zero") == "must be > 0 (got 0)");
  CHECK(at(d, "/sec/r") == "must be in [0, 10] (got 11)");
  // the unknown key as a JSON Pointer token (RFC 6901: "/" -> "~1", "~" -> "~0"), with the
  // keys that were known there
  const std::string unknown = at(d, "/sec/a~1b~0c");
  CHECK(unknown.find("unknown key (known keys here: ") == 0);
  CHECK(unknown.find("absent") != std::string::npos);
  CHECK(d.items().size() == 15);
}

TEST_CASE("JsonObject: a non-object and a missing section read nothing") {
  Diagnostics d;
  const json arr = json::array({1, 2});
  JsonObject o(arr, "/x", d);
  CHECK_FALSE(o.valid());
  CHECK(at(d, "/x").find("must be an object") == 0);
  CHECK_FALSE(o.number("k", true));  // no second error for what cannot be read
  o.finish();
  CHECK(d.items().size() == 1);
  JsonObject missing("/y", d);
  CHECK_FALSE(missing.valid());
  CHECK_FALSE(missing.has("k"));
  CHECK_FALSE(missing.string("k", true));
  missing.finish();
  CHECK(d.items().size() == 1);
}
