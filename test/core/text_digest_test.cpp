// FNV-1a 64-bit digests of texts (core/text_digest.cpp).

#include "core/text_digest.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace mast;

TEST_CASE("text digest: FNV-1a 64's published test vectors, as 16 hex digits") {
  // the offset basis, and vectors of the FNV reference test suite
  CHECK(text_digest("") == "cbf29ce484222325");
  CHECK(text_digest("a") == "af63dc4c8601ec8c");
  CHECK(text_digest("foobar") == "85944171f73967e8");
}

TEST_CASE("text digest: every byte counts, embedded NULs included") {
  const std::string a("ab\0c", 4), b("ab\0d", 4), c("ab", 2);
  CHECK(text_digest(a) != text_digest(b));
  CHECK(text_digest(a) != text_digest(c));
  CHECK(text_digest(a).size() == 16);
}
