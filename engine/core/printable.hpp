#pragma once
// Text from a scenario or a command line, made safe to print: control characters escaped, so
// that a name cannot forge an error line or send a terminal escape sequence.

#include <cstddef>
#include <string>

namespace mast {

/// s with every control character (bytes 0x00-0x1f and 0x7f) written as the two to four
/// visible characters \n, \r, \t, \e or \xNN; every other byte (UTF-8 included) is kept.
std::string printable(const std::string& s);

/// printable(s) cut to at most max_chars input bytes, with "... (N bytes)" when it was longer
/// (for quoting a value that may be huge in a message).
std::string printable_excerpt(const std::string& s, std::size_t max_chars);

}  // namespace mast
