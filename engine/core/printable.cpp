#include "core/printable.hpp"

#include <cstdio>

namespace mast {

std::string printable(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
      continue;
    }
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case 0x1b: out += "\\e"; break;
      default: {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", c);
        out += buf;
      }
    }
  }
  return out;
}

std::string printable_excerpt(const std::string& s, std::size_t max_chars) {
  if (s.size() <= max_chars) return printable(s);
  return printable(s.substr(0, max_chars)) + "... (" + std::to_string(s.size()) + " bytes)";
}

}  // namespace mast
