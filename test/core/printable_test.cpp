// Text made safe to print (engine/core/printable.cpp).

#include <doctest/doctest.h>

#include <string>

#include "core/printable.hpp"

TEST_CASE("printable: control characters become visible escapes, other bytes stay") {
  CHECK(mast::printable("plain name_1-2") == "plain name_1-2");
  CHECK(mast::printable("a\nb\rc\td") == "a\\nb\\rc\\td");
  CHECK(mast::printable("\x1b[31mred") == "\\e[31mred");
  CHECK(mast::printable(std::string("nul\0x", 5)) == "nul\\x00x");
  CHECK(mast::printable("bell\x07 del\x7f") == "bell\\x07 del\\x7f");
  CHECK(mast::printable("caf\xc3\xa9") == "caf\xc3\xa9");  // UTF-8 kept
  // nothing printable(s) returns holds a control byte, for every byte value
  for (int c = 0; c < 256; ++c) {
    const std::string out = mast::printable(std::string(1, static_cast<char>(c)));
    for (char o : out) CHECK((static_cast<unsigned char>(o) >= 0x20 && o != 0x7f));
  }
}

TEST_CASE("printable_excerpt: a long value is cut and its length given") {
  CHECK(mast::printable_excerpt("short", 10) == "short");
  CHECK(mast::printable_excerpt(std::string(1000, 'x'), 4) == "xxxx... (1000 bytes)");
  CHECK(mast::printable_excerpt("a\nbcdef", 2) == "a\\n... (7 bytes)");
}
